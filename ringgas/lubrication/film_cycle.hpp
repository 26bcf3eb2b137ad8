#pragma once
// One ring's oil film over a prescribed engine cycle: a driver for the film model on its own,
// before it is coupled into the cycle solver (seed Ch. 3, Fig. 24-27 and l. 688; friction
// work Eq. 40).
//
// The piston moves by the slider crank (piston_kinematics.hpp) at constant speed; the ring
// rides with it (its own motion in the groove is ignored), so it slides along the liner at
// U = -omega ds/dtheta (up +). The gas pressures above, behind and below the ring are given
// functions of the crank angle. The radial load on the film is that of a ring whose inner face
// spans the face's height H and carries the groove's gas, with the face-load model's split at
// the contact point z_c (ring_face_loads.hpp, Eq. 17's form for a rectangle):
//   W = q_t + p_behind H - (p_above (H - z_c) + p_below z_c),   q_t = 2 F_t / D.
// The oil's viscosity follows the liner temperature at the ring's position
// (x = s(theta) + depth below the top ring) through Vogel's formula.
//
// The state y = h_min / sigma is integrated with CVODE (or, staggered_step_deg > 0, as the
// coupled cycle does by default: film_track.hpp) (ode_integrator.hpp; BDF, relative
// tolerance 1e-6, absolute 1e-6) from the quasi-static film at 0 deg, cycle after cycle (720 deg
// each) until y at the cycle's end repeats within `periodic_tolerance` (relative, for |y| > 1);
// the friction work per cycle is a
// quadrature state: W_f = integral over the cycle of -F U pi D dt [J] (Eq. 40 with the ring's
// circumference pi D), FMEP = W_f / V_d with V_d = pi D^2 / 4 x stroke, power = W_f x rpm/120.
#include <functional>
#include <vector>

#include "ringgas/lubrication/liner_temperature.hpp"
#include "ringgas/lubrication/oil_viscosity.hpp"
#include "ringgas/lubrication/ring_film.hpp"
#include "ringgas/piston_kinematics.hpp"

namespace ringtwist::ringgas::lube {

struct FilmCycleGas {
  double above_Pa = 0.0, behind_Pa = 0.0, below_Pa = 0.0;
};

struct FilmCycleSetup {
  CrankGeometry crank;
  double bore_m = 0.0;
  double speed_rpm = 0.0;
  VogelConstants oil;
  LinerTemperatureProfile liner;
  std::function<FilmCycleGas(double crank_deg)> gas;  ///< periodic over 720 deg
  double output_step_deg = 1.0;
  int max_cycles = 10;
  double periodic_tolerance = 1e-4;  ///< on y = h_min / sigma between cycle ends
  double relative_tolerance = 1e-6;  ///< CVODE
  /// > 0: h_min integrated by the cycle's staggered film steps (film_track.hpp) of this nominal
  /// size [deg] with the exact inputs, the friction work by the trapezoidal rule on the output
  /// samples; 0: by CVODE (relative_tolerance), the work as its quadrature.
  double staggered_step_deg = 0.0;
};

struct FilmCycleRing {
  FaceProfile profile;
  RingFilmParameters film;
  double tension_N = 0.0;          ///< F_t (q_t = 2 F_t / D)
  double depth_below_top_m = 0.0;  ///< groove position below the top ring's (liner temperature)
  /// Twist [rad] at the crank angle [deg]; empty: untwisted.
  std::function<double(double crank_deg)> twist;
};

struct FilmCycleSample {
  double crank_deg = 0.0;
  double sliding_velocity_m_s = 0.0;
  double viscosity_Pa_s = 0.0;
  double radial_load_N_per_m = 0.0;
  RingFilmResult film;  ///< h_min, loads, friction, wetted width, ... at this angle
};

struct FilmCycleResult {
  std::vector<FilmCycleSample> samples;  ///< the last cycle, every output_step_deg
  int cycles = 0;
  bool converged = false;
  double friction_work_J = 0.0;   ///< per cycle, the whole ring
  double fmep_Pa = 0.0;           ///< friction mean effective pressure of this ring
  double friction_power_W = 0.0;  ///< mean over the cycle
  double min_h_m = 0.0, min_h_deg = 0.0, max_h_m = 0.0, max_h_deg = 0.0;
};

/// Throws std::invalid_argument for an invalid setup, ringgas::OdeError if CVODE fails.
FilmCycleResult run_film_cycle(const FilmCycleSetup& setup, const FilmCycleRing& ring);

}  // namespace ringtwist::ringgas::lube
