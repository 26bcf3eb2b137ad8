#pragma once
// Combustion-chamber pressure over the four-stroke cycle: a periodic (720 deg) trace,
// interpolated linearly between samples.
#include <string>
#include <vector>

namespace ringtwist::ringgas {

class PressureTrace {
 public:
  PressureTrace() = default;
  /// Samples at crank angles [deg] (any order, mapped into [0, 720)) and pressures [Pa].
  /// Throws std::invalid_argument (naming `source`) for a trace that does not cover the cycle
  /// (a gap of more than kMaxGap_deg between samples, periodically), non-positive or
  /// non-finite pressures, or conflicting duplicate angles.
  PressureTrace(std::vector<double> angle_deg, std::vector<double> pressure_Pa,
                const std::string& source = "trace");

  /// Pressure [Pa] at a crank angle [deg] (any value; the cycle repeats every 720 deg).
  [[nodiscard]] double pressure_Pa(double angle_deg) const;
  [[nodiscard]] double peak_Pa() const;
  [[nodiscard]] const std::vector<double>& angles_deg() const { return angle_; }
  [[nodiscard]] const std::vector<double>& pressures_Pa() const { return pressure_; }

  static constexpr double kMaxGap_deg = 10.0;

 private:
  std::vector<double> angle_, pressure_;
};

/// A zero-dimensional firing trace, documented as an approximation (the seed used Ford's
/// GESIM): intake at manifold pressure, polytropic compression from BDC, Wiebe heat release
/// into a single zone dp/dtheta = -gamma p/V dV/dtheta + (gamma - 1)/V dQ/dtheta, expansion,
/// exponential blow-down after exhaust-valve opening to the exhaust pressure.
struct FiringTraceParameters {
  double bore_m = 0.0, stroke_m = 0.0, rod_length_m = 0.0;
  double compression_ratio = 9.0;
  double manifold_pressure_Pa = 0.0;
  double exhaust_pressure_Pa = 105e3;
  double intake_temperature_K = 320.0;
  double volumetric_efficiency = 0.85;
  double air_fuel_ratio = 14.6;
  double fuel_lower_heating_value_J_per_kg = 44e6;
  double heat_released_fraction = 0.70;  ///< combustion efficiency x (1 - heat losses)
  double gamma = 1.3;
  double gas_constant_J_per_kgK = 287.0;
  double spark_deg = 345.0;  ///< start of combustion (15 deg before firing TDC)
  double burn_duration_deg = 50.0;
  double wiebe_a = 5.0, wiebe_m = 2.0;
  double exhaust_opening_deg = 490.0;  ///< 130 deg after firing TDC
  double blowdown_deg = 12.0;          ///< e-folding angle of the blow-down
};

/// Generates the trace on a 0.25 deg grid. Throws std::invalid_argument for bad parameters.
PressureTrace generate_firing_trace(const FiringTraceParameters& p);

}  // namespace ringtwist::ringgas
