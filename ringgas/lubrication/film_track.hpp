#pragma once
// The staggered integration of one ring's oil film in the cycle (docs/lubrication.md
// "Staggered film"; the default coupling, pack_model.hpp).
//
// The film's state h_min obeys dh_min/dt = V(h_min, inputs(t)) (ring_film.hpp: the radial
// balance fixes the squeeze velocity V), its inputs (the lands' pressures, the radial load,
// the sliding velocity, the viscosity) set by the gas and the ring. Integrated with the cycle's
// CVODE state (the monolithic coupling) every right-hand side solves every ring's film, ~2 per
// integrator step, and the steps are set by the gas and the rings' flank events (~0.1 deg at
// 2000 rpm), far shorter than the film needs. Here the film has its own steps, at most the
// nominal H = lubrication.film_step_deg and ending on the grid T_0 + j H when they reach it:
// the variable-step second-order backward differentiation formula (BDF2, step ratio w),
//   h_{n+1} - ((1+w)^2 h_n - w^2 h_{n-1}) / (1+2w) = (1+w)/(1+2w) H V(h_{n+1}, inputs(T_{n+1})),
// implicit in h_min (the film is stiff: it relaxes to its balance within ~0.1 ms at mid-stroke,
// within tau = 2 us where it cannot resist separation, ring_film.hpp); backward Euler for the
// first step, after a large change of h and where BDF2 would pass the travel limit. Solved by
// Newton's method with secant slopes on the scalar h_{n+1} (each iteration one film solve; the
// residual is monotone in h where dV/dh <= 0), safeguarded by a bracket and the film's range.
// Shorter steps where an error estimate asks: h's own, and the chords of the film's axial
// force and load moment, which the cycle interpolates. The cycle's right-hand sides take
// the film's friction, pressure force and centre of load from the nodes, linear in t between
// them (continuous: the owner makes a node before the integrator looks past the last one, and
// never changes it, so the forcing the integrator sees does not move under it), and its
// boundary friction from the interpolated asperity load with the live sliding velocity (its
// sign changes within 0.05 deg at the dead centres). The owner (pack_model.cpp) predicts the
// inputs at a node ahead of the integrator from samples of the cycle's state at step ends:
// linear in t for the pressures and the load, the ring's groove velocity held; the piston's
// velocity and the liner temperature are exact functions of t.
#include <cstddef>
#include <deque>
#include <functional>

#include "ringgas/lubrication/ring_film.hpp"

namespace ringtwist::ringgas::lube {

/// One node of the film's own steps: its time, state and film result.
struct FilmNode {
  double t_s = 0.0;
  double h_min_m = 0.0;
  RingFilmResult result;
};

/// What the cycle's right-hand side takes from the film at a time between nodes.
struct FilmTrackValues {
  double h_min_m = 0.0;
  double dh_min_dt_m_s = 0.0;
  double hydrodynamic_load_N_per_m = 0.0;
  double asperity_load_N_per_m = 0.0;
  double hydrodynamic_friction_N_per_m = 0.0;  ///< Couette + Poiseuille shear, up +
  double pressure_axial_N_per_m = 0.0;
  double load_centre_z_m = 0.0;
  double wetted_width_m = 0.0;
};

/// The values of a film result (its h_min, rate, loads, shear, pressure force, centre of load,
/// wetted width).
FilmTrackValues film_values(const RingFilmResult& r);

class FilmTrack {
 public:
  /// Starts at time t [s] from h_min [m] with the film's inputs there (in.h_min_m is ignored):
  /// two solves. Nodes follow every `step_s` [s] from t; those more than `kept_s` [s] older
  /// than the newest are dropped (the cycle never looks back further than its longest step).
  void start(RingFilm& film, double t_s, double h_min_m, double step_s, double kept_s,
             RingFilmInputs in);
  [[nodiscard]] bool started() const { return count_ > 0; }
  /// The oldest node kept.
  [[nodiscard]] double first_time_s() const;
  [[nodiscard]] double last_time_s() const;
  /// One step to the next node, at most the nominal step ahead; `inputs_at(T)`: the film's
  /// inputs predicted at T (their h_min_m is ignored). Throws std::runtime_error when
  /// Newton's method does not converge at the shortest step.
  void step(RingFilm& film, const std::function<RingFilmInputs(double)>& inputs_at);
  /// Linear between the nodes around t (beyond the last node: along the last two; before the
  /// oldest kept: the oldest).
  [[nodiscard]] FilmTrackValues at(double t_s) const;

 private:
  [[nodiscard]] const FilmNode& node(int back) const {  // 0: the newest
    return nodes_[nodes_.size() - 1 - static_cast<std::size_t>(back)];
  }
  // The implicit step h - base = beta_H V(h) from the first iterate h: false if Newton's
  // method did not converge.
  bool solve_step(RingFilm& film, RingFilmInputs& in, double base, double beta_H, double h,
                  FilmNode& out);
  std::deque<FilmNode> nodes_;
  long count_ = 0;  // nodes made since the start
  double t0_ = 0.0, step_ = 0.0, kept_ = 0.0;
  double next_step_ = 0.0;  // the step the error estimate asks for next
  double dV_dh_ = 0.0;      // the last converged secant slope of V(h) [1/s]
};

}  // namespace ringtwist::ringgas::lube
