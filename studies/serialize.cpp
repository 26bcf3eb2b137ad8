#include "studies/serialize.hpp"

namespace ringtwist::studies {

void write_point(ByteWriter& w, const PointResult& p) {
  w.put(p.point.speed_rpm);
  w.put(p.point.manifold_vacuum_inHg);
  w.put(static_cast<long>(p.ok));
  w.put(p.error);
  w.put(static_cast<long>(p.converged));
  w.put(static_cast<long>(p.cycles));
  for (double v : {p.blowby_kg_per_cycle, p.blowby_L_per_min, p.backflow_kg_per_cycle,
                   p.intake_air_kg_per_cycle, p.blowby_per_intake_air, p.backflow_per_intake_air,
                   p.peak_chamber_pressure_Pa, p.peak_chamber_pressure_deg, p.mass_residual_rel})
    w.put(v);
  w.put(p.peak_volume_pressure_Pa);
  w.put(p.peak_volume_pressure_deg);
  w.put(static_cast<long>(p.rings.size()));
  for (const RingPointResult& r : p.rings) {
    for (double v : {r.collapse_deg, r.lower_fraction, r.upper_fraction, r.between_fraction,
                     r.peak_abs_axial_force_N, r.peak_abs_twisting_moment_Nm})
      w.put(v);
    w.put(r.outputs_off_area_grid);
  }
}

PointResult read_point(ByteReader& r) {
  PointResult p;
  p.point.speed_rpm = r.real();
  p.point.manifold_vacuum_inHg = r.real();
  p.ok = r.integer() != 0;
  p.error = r.text();
  p.converged = r.integer() != 0;
  p.cycles = static_cast<int>(r.integer());
  for (double* v :
       {&p.blowby_kg_per_cycle, &p.blowby_L_per_min, &p.backflow_kg_per_cycle,
        &p.intake_air_kg_per_cycle, &p.blowby_per_intake_air, &p.backflow_per_intake_air,
        &p.peak_chamber_pressure_Pa, &p.peak_chamber_pressure_deg, &p.mass_residual_rel})
    *v = r.real();
  p.peak_volume_pressure_Pa = r.reals();
  p.peak_volume_pressure_deg = r.reals();
  p.rings.resize(static_cast<std::size_t>(r.integer()));
  for (RingPointResult& ring : p.rings) {
    for (double* v :
         {&ring.collapse_deg, &ring.lower_fraction, &ring.upper_fraction, &ring.between_fraction,
          &ring.peak_abs_axial_force_N, &ring.peak_abs_twisting_moment_Nm})
      *v = r.real();
    ring.outputs_off_area_grid = r.integer();
  }
  return p;
}

void write_outcome(ByteWriter& w, const PointOutcome& p) {
  w.put(static_cast<long>(p.ok));
  w.put(static_cast<long>(p.converged));
  w.put(static_cast<long>(p.cycles));
  for (double v : {p.blowby_kg_per_cycle, p.blowby_L_per_min, p.backflow_kg_per_cycle, p.travel_m})
    w.put(v);
  w.put(p.error);
}

PointOutcome read_outcome(ByteReader& r) {
  PointOutcome p;
  p.ok = r.integer() != 0;
  p.converged = r.integer() != 0;
  p.cycles = static_cast<int>(r.integer());
  for (double* v :
       {&p.blowby_kg_per_cycle, &p.blowby_L_per_min, &p.backflow_kg_per_cycle, &p.travel_m})
    *v = r.real();
  p.error = r.text();
  return p;
}

void write_area_matrices(ByteWriter& w, const mesh::AreaMatrices& m) {
  w.put(m.axial_force_N);
  w.put(m.twisting_moment_Nm);
  for (const auto* rows : {&m.area_above_m2, &m.area_below_m2}) {
    w.put(static_cast<long>(rows->size()));
    for (const std::vector<double>& row : *rows) w.put(row);
  }
  w.put(static_cast<long>(m.floating.size()));
  for (const std::vector<char>& row : m.floating) w.put(std::string(row.begin(), row.end()));
  for (double v : {m.side_clearance_m, m.throat_circumference_m, m.static_twist_mean_rad,
                   m.static_twist_free_mean_rad})
    w.put(v);
  w.put(m.static_twist_theta_rad);
  w.put(m.static_twist_rad);
  w.put(m.static_twist_free_rad);
  w.put(m.contact_iterations);
}

mesh::AreaMatrices read_area_matrices(ByteReader& r) {
  mesh::AreaMatrices m;
  m.axial_force_N = r.reals();
  m.twisting_moment_Nm = r.reals();
  for (auto* rows : {&m.area_above_m2, &m.area_below_m2}) {
    rows->resize(static_cast<std::size_t>(r.integer()));
    for (std::vector<double>& row : *rows) row = r.reals();
  }
  m.floating.resize(static_cast<std::size_t>(r.integer()));
  for (std::vector<char>& row : m.floating) {
    const std::string s = r.text();
    row.assign(s.begin(), s.end());
  }
  for (double* v : {&m.side_clearance_m, &m.throat_circumference_m, &m.static_twist_mean_rad,
                    &m.static_twist_free_mean_rad})
    *v = r.real();
  m.static_twist_theta_rad = r.reals();
  m.static_twist_rad = r.reals();
  m.static_twist_free_rad = r.reals();
  m.contact_iterations = r.integer();
  return m;
}

}  // namespace ringtwist::studies
