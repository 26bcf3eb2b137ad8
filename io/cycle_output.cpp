#include "io/cycle_output.hpp"

#include <cstdio>
#include <sstream>

#include "common/number_text.hpp"
#include "io/csv_text.hpp"
#include "io/point_json.hpp"
#include "io/ring_position_io.hpp"
#include "studies/operating_point.hpp"

namespace ringtwist::io {

CycleColumns cycle_columns(const ringgas::EngineCase& e, const ringgas::CycleResult& r) {
  CycleColumns c;
  auto add = [&c](std::string name) {
    c.names.push_back(std::move(name));
    c.values.emplace_back();
  };
  add("crank_angle_deg");
  add("p_chamber_Pa");
  for (const std::string& v : r.volume_names) add("p_" + csv_column_name(v) + "_Pa");
  for (const ringgas::RingInPack& ring : e.rings) {
    const std::string n = csv_column_name(ring.name);
    add(n + (ring.mode == ringgas::RingMode::Twist ? "_scaled_area_ratio_m" : "_position_m"));
    for (const char* q : {"_axial_force_N", "_twisting_moment_Nm", "_area_above_m2",
                          "_area_below_m2", "_friction_N"})
      add(n + q);
    if (e.lubrication.enabled)
      for (const char* q : {"_film_h_min_m", "_film_hydrodynamic_load_N_per_m",
                            "_film_asperity_load_N_per_m", "_film_wetted_width_m"})
        add(n + q);
  }
  for (const ringgas::PathTotal& p : r.paths) add("mdot_" + csv_column_name(p.name) + "_kg_s");
  for (std::vector<double>& v : c.values) v.reserve(r.rows.size());
  for (const ringgas::CycleRow& row : r.rows) {
    std::size_t k = 0;
    auto put = [&](double v) { c.values[k++].push_back(v); };
    put(row.crank_angle_deg);
    put(row.chamber_pressure_Pa);
    for (double p : row.volume_pressure_Pa) put(p);
    for (const ringgas::RingState& st : row.rings) {
      put(st.position_m);
      put(st.axial_force_N);
      put(st.twisting_moment_Nm);
      put(st.area_above_m2);
      put(st.area_below_m2);
      put(st.friction_N);
      if (e.lubrication.enabled) {
        put(st.film_h_min_m);
        put(st.film_hydrodynamic_load_N_m);
        put(st.film_asperity_load_N_m);
        put(st.film_wetted_width_m);
      }
    }
    for (double m : row.path_mass_flow_kg_s) put(m);
  }
  return c;
}

std::string cycle_csv(const ringgas::EngineCase& e, const ringgas::CycleResult& r) {
  const CycleColumns c = cycle_columns(e, r);
  std::ostringstream s;
  for (std::size_t k = 0; k < c.names.size(); ++k) s << (k ? "," : "") << c.names[k];
  s << "\n";
  char b[48];
  for (std::size_t i = 0; i < r.rows.size(); ++i) {
    // The crank angle with 4 decimals, everything else with 9 significant digits.
    std::snprintf(b, sizeof b, "%.4f", c.values[0][i]);
    s << b;
    for (std::size_t k = 1; k < c.names.size(); ++k) {
      std::snprintf(b, sizeof b, ",%.9g", c.values[k][i]);
      s << b;
    }
    s << "\n";
  }
  return s.str();
}

nlohmann::json cycle_summary_json(const ringgas::EngineCase& e, const ringgas::CycleResult& r,
                            double seconds) {
  const studies::PointResult p =
      studies::summarize(e, {e.speed_rpm, studies::vacuum_inHg(e.manifold_pressure_Pa)}, r);
  std::vector<std::string> names;
  for (const ringgas::RingInPack& ring : e.rings) names.push_back(ring.name);
  nlohmann::json j = point_json(p, names, r.volume_names);
  j["case"] = e.name;
  j["cycle_change_over_tolerance"] = r.cycle_change;
  j["blowby_L_per_min_note"] = "normal litres: gas at 0 degC and 1 atm (101.325 kPa)";
  j["backflow_note"] =
      "gas returning toward the chamber through the top ring (its end gap, its face and from "
      "behind it) per cycle (Ejakov 1998, Fig. 21)";
  j["top_land_crevice_backflow_kg_per_cycle"] = r.top_land_crevice_backflow_kg_per_cycle;
  nlohmann::json paths = nlohmann::json::array();
  for (const ringgas::PathTotal& pt : r.paths)
    paths.push_back({{"name", pt.name},
                     {"from", pt.from},
                     {"to", pt.to},
                     {"forward_kg_per_cycle", pt.forward_kg},
                     {"backward_kg_per_cycle", pt.backward_kg},
                     {"net_kg_per_cycle", pt.forward_kg - pt.backward_kg}});
  j["paths"] = paths;
  for (std::size_t k = 0; k < e.rings.size(); ++k) {
    j["rings"][k]["mode"] = e.rings[k].mode == ringgas::RingMode::Twist ? "twist" : "no_twist";
    j["rings"][k]["mass_kg"] = e.rings[k].mass_kg;
    j["rings"][k]["friction_power_W"] = r.friction_power_W[k];
    j["rings"][k]["fmep_Pa"] = r.fmep_Pa[k];
  }
  j["manifold_pressure_Pa"] = e.manifold_pressure_Pa;
  std::string friction_model = "empirical, Ejakov 1998 Eq. 12-13";
  if (e.lubrication.enabled)
    friction_model = e.lubrication.staggered_film
                         ? "ring-face oil film, staggered on " +
                               number_text(e.lubrication.film_step_deg) +
                               "-deg steps (docs/lubrication.md)"
                         : "ring-face oil film, monolithic (docs/lubrication.md)";
  j["friction_model"] = friction_model;
  double pack_power = 0, pack_fmep = 0;
  for (std::size_t k = 0; k < e.rings.size(); ++k) {
    pack_power += r.friction_power_W[k];
    pack_fmep += r.fmep_Pa[k];
  }
  j["pack_friction_power_W"] = pack_power;
  j["pack_fmep_Pa"] = pack_fmep;
  j["chamber_source"] = e.chamber.measured ? "trace" : "model";
  if (!e.chamber.measured) {
    j["chamber_model"] = {{"residual_mass_fraction", r.chamber.residual_mass_fraction},
                          {"imep_Pa", r.chamber.imep_Pa},
                          {"pumping_work_J", r.chamber.pumping_work_J},
                          {"heat_released_J", r.chamber.heat_released_J},
                          {"wall_heat_loss_J", r.chamber.wall_heat_loss_J},
                          {"burn_duration_deg", r.chamber.burn_duration_deg}};
  } else {
    for (const char* k :
         {"intake_air_kg_per_cycle", "blowby_per_intake_air", "backflow_per_intake_air"})
      j.erase(k);  // unknown for a measured trace
  }
  j["integrator"] = {
      {"steps", r.ode.steps}, {"rhs_evaluations", r.ode.rhs_evaluations}, {"events", r.ode.events}};
  j["wall_time_s"] = seconds;
  j["conventions"] =
      "SI units; crank angle 0 = TDC at the start of intake; mass flow positive from a path's "
      "'from' volume to its 'to' volume; " +
      std::string(kSignNote);
  return j;
}

}  // namespace ringtwist::io
