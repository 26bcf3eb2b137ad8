#include "ringgas/engine_case.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "common/number_text.hpp"

namespace ringtwist::ringgas {

namespace {
void require(bool ok, const std::string& field, const std::string& message) {
  if (!ok) throw std::invalid_argument(field + ": " + message);
}
void positive(double v, const std::string& field, const std::string& unit) {
  require(std::isfinite(v) && v > 0.0, field, "must be > 0 " + unit + ", got " + number_text(v));
}
}  // namespace

ChamberCycle chamber_cycle(const EngineCase& e) {
  if (e.chamber.measured) {
    ChamberCycle c;
    c.trace = *e.chamber.measured;
    const auto& p = c.trace.pressures_Pa();
    const auto peak = std::max_element(p.begin(), p.end());
    c.peak_pressure_Pa = *peak;
    c.peak_pressure_angle_deg = c.trace.angles_deg()[static_cast<std::size_t>(peak - p.begin())];
    return c;
  }
  return run_chamber_model(e.chamber.model, e.bore_m, e.crank, e.gas, e.speed_rpm,
                           e.manifold_pressure_Pa);
}

std::vector<double> land_diameters(const EngineCase& e) {
  const double top = e.top_land_diameter_m > 0.0
                         ? e.top_land_diameter_m
                         : e.bore_m - 2.0 * e.top_land_flow_area_m2 / (std::numbers::pi * e.bore_m);
  std::vector<double> d{top};
  for (const RingInPack& r : e.rings)
    d.push_back(r.land_below_diameter_m > 0.0 ? r.land_below_diameter_m : top);
  return d;
}

void validate(const EngineCase& e) {
  positive(e.bore_m, "engine.bore_mm", "m");
  positive(e.crank.crank_radius_m, "engine.stroke_mm", "m");
  require(e.crank.rod_length_m > e.crank.crank_radius_m, "engine.rod_length_mm",
          "must exceed half the stroke");
  require(e.speed_rpm >= 100 && e.speed_rpm <= 20000, "engine.speed_rpm",
          "must be in [100, 20000], got " + number_text(e.speed_rpm));
  require(e.gas.gamma > 1.0 && e.gas.gamma < 1.7, "gas.gamma",
          "must be in (1, 1.7), got " + number_text(e.gas.gamma));
  require(e.gas.discharge_coefficient > 0 && e.gas.discharge_coefficient <= 1,
          "gas.discharge_coefficient",
          "must be in (0, 1], got " + number_text(e.gas.discharge_coefficient));
  positive(e.gas.gas_constant_J_per_kgK, "gas.gas_constant_J_per_kgK", "J/(kg K)");
  positive(e.crankcase_pressure_Pa, "crankcase.pressure_kPa", "Pa");
  positive(e.crankcase_temperature_K, "crankcase.temperature_K", "K");
  positive(e.top_land_volume_m3, "top_land.volume_mm3", "m^3");
  positive(e.top_land_temperature_K, "top_land.temperature_K", "K");
  require(std::isfinite(e.top_land_flow_area_m2) && e.top_land_flow_area_m2 >= 0.0,
          "top_land.flow_area_mm2",
          "must be >= 0 m^2 (0: sealed), got " + number_text(e.top_land_flow_area_m2));
  auto land_diameter = [&](double d, const std::string& field) {
    require(d == 0.0 || (std::isfinite(d) && d > 0.5 * e.bore_m && d < e.bore_m), field,
            "must be in (" + number_text(0.5 * e.bore_m * 1e3) + ", " +
                number_text(e.bore_m * 1e3) + ") mm (a piston land inside the bore), got " +
                number_text(d * 1e3) + " mm");
  };
  land_diameter(e.top_land_diameter_m, "top_land.diameter_mm");
  require(land_diameters(e).front() > 0.5 * e.bore_m, "top_land.flow_area_mm2",
          "implies a top-land clearance of more than a quarter of the bore: give "
          "top_land.diameter_mm");
  positive(e.chamber_gas_temperature_K, "chamber.gas_temperature_K", "K");
  require(e.oil_viscosity_Pa_s >= 0 && e.oil_viscosity_Pa_s < 10, "oil.viscosity_mPa_s",
          "must be in [0, 10000) mPa s");
  if (e.chamber.measured) {
    require(!e.chamber.measured->angles_deg().empty(), "chamber", "no chamber pressure trace");
  } else {
    validate(e.chamber.model);
    require(std::isfinite(e.manifold_pressure_Pa) && e.manifold_pressure_Pa >= 5e3 &&
                e.manifold_pressure_Pa <= 3e5,
            "engine.manifold_vacuum_inHg",
            "gives a manifold pressure of " + number_text(e.manifold_pressure_Pa / 1e3) +
                " kPa; allowed 5 - 300 kPa");
  }
  require(!e.rings.empty() && e.rings.size() <= 3, "rings",
          "the pack needs 1 to 3 rings, got " + std::to_string(e.rings.size()));
  for (std::size_t k = 0; k < e.rings.size(); ++k) {
    const RingInPack& r = e.rings[k];
    const std::string f = "rings[" + std::to_string(k) + "].";
    positive(r.mass_kg, f + "mass_g", "kg");
    require(r.end_gap_area_m2 >= 0, f + "end_gap_area_mm2", "must be >= 0");
    positive(r.groove_volume_m3, f + "groove_volume_mm3", "m^3");
    positive(r.groove_temperature_K, f + "groove_temperature_K", "K");
    if (k + 1 < e.rings.size()) {
      positive(r.land_below_volume_m3, f + "land_below_volume_mm3", "m^3");
      positive(r.land_below_temperature_K, f + "land_below_temperature_K", "K");
    }
    land_diameter(r.land_below_diameter_m, f + "land_below_diameter_mm");
    const std::vector<double> lands = land_diameters(e);
    for (std::size_t j : {k, k + 1})
      require(lands[j] > r.ring.groove.root_diameter_m,
              j == 0 ? std::string("top_land.diameter_mm")
                     : "rings[" + std::to_string(j - 1) + "].land_below_diameter_mm",
              "the land (" + number_text(lands[j] * 1e3) +
                  " mm) must be wider than the groove root of " + f + "case (" +
                  number_text(r.ring.groove.root_diameter_m * 1e3) + " mm)");
    require(std::isfinite(r.seal_band_width_m) && r.seal_band_width_m >= 0 &&
                r.seal_band_width_m <= r.ring.section.radial_width_m,
            f + "seal_band_width_mm",
            "must be in [0, " + number_text(r.ring.section.radial_width_m * 1e3) +
                "] mm (the ring's radial width), got " + number_text(r.seal_band_width_m * 1e3) +
                " mm");
    const double land = r.face_land_width_m > 0 ? r.face_land_width_m : r.ring.section.height_m;
    require(r.face_land_width_m >= 0 && r.face_land_width_m <= r.ring.section.height_m,
            f + "face_land_width_mm",
            "must be in [0, " + number_text(r.ring.section.height_m * 1e3) +
                "] mm (the ring's height; 0: the whole face), got " +
                number_text(r.face_land_width_m * 1e3) + " mm");
    require(r.face_edge_radius_m >= 0 && r.face_edge_radius_m <= 0.5 * land,
            f + "face_edge_radius_mm",
            "must be in [0, " + number_text(0.5 * land * 1e3) +
                "] mm (half the running face's width), got " +
                number_text(r.face_edge_radius_m * 1e3) + " mm");
    require(r.restitution >= 0 && r.restitution <= 1, f + "restitution", "must be in [0, 1]");
    require(r.squeeze_factor >= 0 && r.squeeze_factor <= 1, f + "squeeze_factor",
            "must be in [0, 1]");
    require(r.adhesion_factor >= 0 && r.adhesion_factor <= 1, f + "adhesion_factor",
            "must be in [0, 1]");
    positive(r.min_film_m, f + "min_film_um", "m");
    require(r.mode == RingMode::NoTwist || r.areas != nullptr, f + "mode",
            "twist mode needs the ring's area matrices");
    require(std::abs(r.ring.bore_diameter_m - e.bore_m) < 1e-6 * e.bore_m, f + "case",
            "the ring case's bore (" + number_text(r.ring.bore_diameter_m * 1e3) +
                " mm) differs from the engine's (" + number_text(e.bore_m * 1e3) + " mm)");
    mesh::validate(r.ring);
  }
  if (e.lubrication.enabled)
    require(e.lubrication.film_step_deg >= 0.01 && e.lubrication.film_step_deg <= 2.0,
            "lubrication.film_step_deg",
            "must be in [0.01, 2] deg, got " + number_text(e.lubrication.film_step_deg));
  require(e.cycle.convergence_tolerance > 0 && e.cycle.convergence_tolerance < 0.1,
          "cycle.convergence_tolerance", "must be in (0, 0.1)");
  require(e.cycle.max_cycles >= 2 && e.cycle.max_cycles <= 1000, "cycle.max_cycles",
          "must be in [2, 1000]");
  require(e.cycle.output_step_deg >= 0.05 && e.cycle.output_step_deg <= 10 &&
              std::abs(720.0 / e.cycle.output_step_deg -
                       std::round(720.0 / e.cycle.output_step_deg)) < 1e-9,
          "cycle.output_step_deg", "must be in [0.05, 10] and divide 720");
  require(e.cycle.relative_tolerance >= 1e-10 && e.cycle.relative_tolerance <= 1e-3,
          "cycle.relative_tolerance", "must be in [1e-10, 1e-3]");
  require(e.cycle.max_step_deg > 0 && e.cycle.max_step_deg <= 10, "cycle.max_step_deg",
          "must be in (0, 10]");
}

}  // namespace ringtwist::ringgas
