#include "ringgas/cycle_solver.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "ringgas/pack_model.hpp"

namespace ringtwist::ringgas {

namespace {
constexpr double kPi = std::numbers::pi;

// Change over a cycle in units of its tolerance (<= 1: converged): volume pressures relative
// to the peak chamber pressure against the case's tolerance, ring positions against
// kPositionTolerance of their clearance (a ring bouncing at the cycle's end differs by a
// fraction of a micrometre from cycle to cycle).
double cycle_change(const PackModel& m, const std::vector<double>& a, const std::vector<double>& b,
                    double p_ref, double tol) {
  const GasNetwork& net = m.network();
  std::vector<double> bp(static_cast<std::size_t>(net.node_count()), 1e5), pa, pb, T;
  net.node_states(a.data(), bp, pa, T);
  net.node_states(b.data(), bp, pb, T);
  double d = 0.0;
  for (int i = 0; i < net.node_count(); ++i)
    if (!net.is_boundary(i)) d = std::max(d, std::abs(pa[i] - pb[i]) / (p_ref * tol));
  for (std::size_t k = 0; k < m.rings().size(); ++k)
    if (m.layout().has_motion(k)) {
      const int x = m.layout().position(k);
      d = std::max(d, std::abs(a[x] - b[x]) / (kPositionTolerance * m.rings()[k].clearance_m));
    }
  return d;
}
}  // namespace

namespace {
OdeOptions ode_options(const EngineCase& e, const PackModel& m) {
  OdeOptions o;
  o.relative_tolerance = e.cycle.relative_tolerance;
  o.absolute_tolerance = m.absolute_tolerances(e.cycle.relative_tolerance);
  o.max_step = e.cycle.max_step_deg * kPi / 180.0 / m.omega();
  return o;
}

const EngineCase& validated(const EngineCase& e) {
  validate(e);
  return e;
}
}  // namespace

CycleStepper::CycleStepper(const EngineCase& e, PressureTrace chamber)
    : e_(e), chamber_(std::move(chamber)), model_(validated(e), chamber_) {
  ode_ =
      std::make_unique<OdeIntegrator>(model_, ode_options(e, model_), 0.0, model_.initial_state());
}

void CycleStepper::set_chamber(PressureTrace chamber) {
  chamber_ = std::move(chamber);
}

CycleStart CycleStepper::cold_start() {
  std::vector<double> y = model_.initial_state();
  return {std::move(y), model_.seats()};
}

CycleResult CycleStepper::run(const CycleStart& start, bool record_rows, double from_deg,
                              double to_deg) {
  const EngineCase& e = e_;
  PackModel& model = model_;
  OdeIntegrator& ode = *ode_;
  const GasNetwork& net = model.network();
  if (start.state.size() != static_cast<std::size_t>(model.layout().size))
    throw std::invalid_argument("warm start: a state of " + std::to_string(start.state.size()) +
                                " components for a pack of " + std::to_string(model.layout().size));
  const double step = e.cycle.output_step_deg;
  const int outputs = static_cast<int>(std::lround((to_deg - from_deg) / step));
  auto on_grid = [step](double a) { return std::abs(a / step - std::round(a / step)) < 1e-9; };
  if (!(from_deg >= 0.0 && to_deg <= 720.0 && outputs >= 1 && on_grid(from_deg) && on_grid(to_deg)))
    throw std::invalid_argument("cycle interval [" + std::to_string(from_deg) + ", " +
                                std::to_string(to_deg) +
                                "] deg: need 0 <= from < to <= 720 on the output step grid");
  CycleResult res;
  for (int node = 0; node < net.node_count(); ++node)
    if (!net.is_boundary(node)) res.volume_names.push_back(net.node_name(node));
  const double s_per_deg = kPi / 180.0 / model.omega();
  const double t0 = from_deg * s_per_deg, t1 = to_deg * s_per_deg;
  const double dt_out = step * s_per_deg;
  model.set_seats(start.seats);
  std::vector<double> y = start.state;
  net.reset_cumulative(y.data());
  model.restart_films();
  ode.reset(t0, y);
  ode.set_stop_time(t1);
  model.impacts().clear();
  res.periodic_start = {y, model.seats()};
  const std::vector<double>& y0 = res.periodic_start.state;
  std::vector<long> clamped(e.rings.size(), 0);
  auto record = [&](double t, const std::vector<double>& state) {
    CycleRow row;
    row.crank_angle_deg = model.omega() * t * 180.0 / kPi;
    model.evaluate(t, state.data(), nullptr, &row.path_mass_flow_kg_s, &row.rings);
    const std::vector<double>& p = model.node_pressures();
    row.chamber_pressure_Pa = p[model.chamber_node()];
    for (int node = 0; node < net.node_count(); ++node)
      if (!net.is_boundary(node)) row.volume_pressure_Pa.push_back(p[node]);
    for (std::size_t k = 0; k < row.rings.size(); ++k) clamped[k] += row.rings[k].clamped ? 1 : 0;
    res.rows.push_back(std::move(row));
  };
  if (record_rows) {
    record(t0, y);
    for (int i = 1; i <= outputs; ++i) {
      const double t = i == outputs ? t1 : t0 + i * dt_out;
      y = ode.advance_to(t);
      if (i < outputs) record(t, y);
    }
  } else {
    y = ode.advance_to(t1);
  }
  model.store_film_states(t1, y);
  // Mass balance of the interval.
  double net_in = 0.0, gross = 0.0, to_crankcase = 0.0;
  for (int j = 0; j < net.path_count(); ++j) {
    PathTotal pt{net.path_name(j), net.node_name(net.path_from(j)), net.node_name(net.path_to(j)),
                 net.forward_mass(y.data(), j), net.backward_mass(y.data(), j)};
    const double fwd = pt.forward_kg, bwd = pt.backward_kg;
    if (net.path_from(j) == model.chamber_node()) {
      net_in += fwd - bwd;
      gross += fwd + bwd;
    }
    if (net.path_to(j) == model.crankcase_node()) {
      to_crankcase += fwd - bwd;
      gross += fwd + bwd;
    }
    res.paths.push_back(pt);
  }
  const double stored = net.volume_mass(y.data()) - net.volume_mass(y0.data());
  res.mass_residual_rel = std::abs(stored - (net_in - to_crankcase)) / std::max(gross, 1e-30);
  res.blowby_kg_per_cycle = to_crankcase;
  const PackRing& top = model.rings().front();
  res.backflow_kg_per_cycle = net.backward_mass(y.data(), top.path_upper) +
                              net.backward_mass(y.data(), top.path_gap) +
                              net.backward_mass(y.data(), top.path_collapse);
  res.top_land_crevice_backflow_kg_per_cycle = net.backward_mass(y.data(), model.chamber_path());
  res.collapse_deg.assign(e.rings.size(), 0.0);
  res.friction_power_W.assign(e.rings.size(), 0.0);
  for (const CycleRow& row : res.rows)
    for (std::size_t k = 0; k < row.rings.size(); ++k) {
      if (row.rings[k].collapse_area_m2 > 0.0) res.collapse_deg[k] += step;
      res.friction_power_W[k] -= row.rings[k].friction_N * row.rings[k].sliding_velocity_m_s /
                                 static_cast<double>(res.rows.size());
    }
  const double displacement_m3 = kPi * 0.25 * e.bore_m * e.bore_m * 2.0 * e.crank.crank_radius_m;
  for (double P : res.friction_power_W) res.fmep_Pa.push_back(P * (t1 - t0) / displacement_m3);
  res.clamped_outputs = clamped;
  res.impacts = model.impacts();
  res.cycles = 1;
  res.cycle_change.push_back(
      cycle_change(model, y0, y, chamber_.peak_Pa(), e.cycle.convergence_tolerance));
  res.end = {y, model.seats()};
  // Normal litres: 0 degC, 1 atm; one cycle every two revolutions.
  const double rho_normal = 101325.0 / (e.gas.gas_constant_J_per_kgK * 273.15);
  res.blowby_L_per_min = res.blowby_kg_per_cycle / rho_normal * 1000.0 * e.speed_rpm / 2.0;
  res.ode = ode.stats();
  return res;
}

CycleResult run_cycles(const EngineCase& e, const CycleStart* warm) {
  validate(e);
  const ChamberCycle chamber = chamber_cycle(e);
  CycleStepper stepper(e, chamber.trace);
  CycleStart start = warm ? *warm : stepper.cold_start();
  CycleResult res;
  std::vector<double> changes;
  for (int cycle = 1; cycle <= e.cycle.max_cycles; ++cycle) {
    // A cold start's first cycle is never the answer (two at least): no output rows for it
    // (the same integration; the rows' evaluations, with every ring's oil film, are a tenth of
    // a lubricated cycle's cost).
    const bool rows = warm || cycle > 1 || cycle == e.cycle.max_cycles;
    res = stepper.run(start, rows);
    changes.push_back(res.cycle_change.front());
    start = res.end;
    res.cycles = cycle;
    if (cycle >= (warm ? 1 : 2) && changes.back() <= 1.0) {
      res.converged = true;
      break;
    }
  }
  res.cycle_change = std::move(changes);
  res.ode = stepper.stats();
  res.chamber = chamber;
  return res;
}

}  // namespace ringtwist::ringgas
