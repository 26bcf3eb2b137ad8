#pragma once
// Mixed lubrication of one ring face: the Reynolds film (reynolds_film.hpp) and the asperity
// contact (asperity_contact.hpp) together carry the ring's radial load (seed Ch. 2, "Piston
// ring lubrication"; Eq. 25-33, 37-39).
//
// Radial balance, per unit circumference [N/m]:
//   W_film(h_min, dh_min/dt) + W_asperity(h_min) = W,    W = q_t - q_in
// with q_t = 2 F_t / D (ring tension) and q_in the net inward gas line load on the section
// (ring_face_loads.hpp: the gas behind the ring pushes it out, the lands' gas on its face in);
// W_film is relative to the face pressures q_in already holds (reynolds_film.hpp).
//
// The film is a state. Its squeeze term makes h_min obey a first-order ODE: given h_min, the
// balance fixes dh_min/dt (film_rates()). The squeeze film's time constant is not small on the
// cycle's scale: for the shipped barrel (R = 35 mm) at h = 1 um carrying W = 300 N/m
// (W = 3 sqrt(2) pi mu |V| R^1.5 / h^1.5, mu = 8 mPa s) the film thins at 0.4 mm/s, a time
// constant h/|V| = 2.4 ms = 29 crank degrees at 2000 rpm, so around the dead centres, where
// the wedge term vanishes, the film's thickness is set by its history, not by the instantaneous
// balance. At mid-stroke the wedge dominates and the film relaxes within ~0.1 ms (1 degree):
// there a quasi-static film (solve_ring_film(), dh/dt = 0) is accurate, at the dead centres it
// would drop to the asperities' equilibrium at once. So: integrate h_min / sigma with the cycle
// (film_rates(); rate (dh_min/dt) / sigma), as run_film_cycle() does. h_min is the nominal
// separation of the mean planes: it may become negative where the asperities carry a load the
// GT pressure at h = 0 (0.62 K E*, ~10 MPa) cannot (a sharp taper edge under 200 N/m); the film
// itself uses the average gap, which stays positive (reynolds_film.hpp).
//
// When the film cannot resist separation at all (every cell cavitated for any dh/dt > 0: e.g.
// a taper face sliding toward its contact edge, whose film only diverges, or a barrel whose
// asperities alone push harder than W) nothing in this inertia-free model limits the
// separation speed. film_rates() therefore adds a small separation damping to the balance,
//   W_film(h, V) - c max(V, 0) + W_asperity(h) = W,   c = (|W| + 1 N/m) tau / h_T,  tau = 2 us,
// so that a film that cannot resist at all separates at V ~ h / tau (d ln h / dt ~ 5e5 /s:
// stiff, and BDF handles it) and the rate stays continuous as the film starts to resist. Where
// the film resists, c is negligible: the shipped barrel's squeeze stiffness dW/dV is ~1e6
// N s/m^2 at h = 1 um, W = 300 N/m, against c = 600 N s/m^2 (0.06 %). Reported as
// separation_damping_N_per_m (= -c max(V, 0)) and `relaxed` when it carries over 1 % of W.
//
// Travel limit: where W <= 0 (the gas on the face and below beats the gas behind and the
// tension: radial collapse) nothing in this inertia-free model stops the ring leaving the
// liner, and as h grows the film's squeeze resistance vanishes: h_min ran to tens of mm with
// rates of +-1e9 sigma/s as W flickered around 0 (the shipped 5.4 L case at 5000-6000 rpm,
// near firing TDC). The ring's radial travel is its back clearance h_max in the groove: a
// separating rate V > 0 is multiplied by 1 - S(x), S the smoothstep 3x^2 - 2x^3 of
// x = (h - h_max/2) / (h_max/2) clamped to [0, 1] (continuous with its slope; 0 at h_max).
// Below h_max/2 (0.15 mm for the shipped top ring, ten times the thickest film of its
// 2000-4000 rpm cycles) nothing changes.
//
// Friction (seed Eq. 37-39): the film's shear on the face (Couette and Poiseuille, with the
// cavity's streamers) plus boundary friction f_b on the asperity load, opposing the sliding
// (f_b W_a tanh(U / U_s), U_s = 1 cm/s as the empirical friction's smoothing,
// ring_dynamics.hpp). The axial force on the ring is friction_N_per_m + pressure_axial_N_per_m.
//
// How the cycle solver uses it (per ring, per right-hand side with the monolithic coupling; the
// default staggered one calls film_rates() from its own steps, film_track.hpp):
//   inputs: twist (twist-mode rings: the twist at the crank angle; the FE's mean twist or 0),
//     U = -omega ds/dtheta + v_ring (piston_kinematics.hpp; v_ring the ring's axial velocity in
//     its groove, up +), p_above / p_below = the lands' pressures, W = q_t - q_in from
//     FaceLoads, mu from oil_viscosity.hpp at the liner temperature where the ring is
//     (liner_temperature.hpp), h_min = sigma y from its state y (absolute tolerance ~1e-6 on
//     y; start from solve_ring_film() at the first instant);
//   outputs: dy/dt = dh_min_dt / sigma; the axial force F += (friction + pressure_axial) x
//     (ring arc x liner contact radius) replacing Eq. 12-13; the twisting moment
//     M += F_friction_total (r_contact - r_c) (the friction's lever, as today) and
//     M += (load_centre_z - z_contact) W r_contact arc (the liner reaction moves from the
//     contact point, where liner_reaction_moment_Nm() and the FE insertion put it, to the
//     film's and asperities' centre of load).
// Each RingFilm keeps its grid and the last active set: one object per ring (not shared
// between threads).
//
// Cells: 24 by default here, equal unless grid_reference_roughness > 0 (film_grid.hpp). The
// cycle (pack_model.cpp) uses 32 graded cells, h_ref = sigma / 10: the oil ring's flat land at
// h ~ sigma carries its load on the last ~10 um of its edge radii, which equal cells do not
// resolve (docs/lubrication.md "Cells": friction power per ring within 0.02 %, 0.03 % and 2 %
// of 192 cells, the cycle's minimum films within 0.2 %, 0.01 % and 0.8 %). Over the shipped
// rings' driver cycle 24 equal cells keep the top ring's minimum film and friction power
// within 1 % of 320 cells and the taper's friction power within 4 % (40 cells: 0.5 % and 2 %). Against the closed forms (tests) the load errors are ~1.5e-2
// (Half-Sommerfeld, tilted pad) and ~5e-3 (Reynolds) at 20 cells, 4e-3 and 4e-4 at 40: use 40
// or more for studies of the film itself.
#include <limits>
#include <vector>

#include "ringgas/lubrication/asperity_contact.hpp"
#include "ringgas/lubrication/face_profile.hpp"
#include "ringgas/lubrication/film_grid.hpp"
#include "ringgas/lubrication/reynolds_film.hpp"

namespace ringtwist::ringgas::lube {

struct RingFilmParameters {
  int cells = 24;  ///< finite volumes on the face (see "Cells" above)
  /// The cells' grading (film_grid.hpp): h_ref = grid_reference_roughness x sigma (0, or
  /// sigma = 0: equal cells) and the share of cells spread evenly.
  double grid_reference_roughness = 0.0;
  double grid_uniform_share = 0.5;
  CavitationCondition condition = CavitationCondition::Reynolds;
  AsperityParameters asperity;        ///< sigma, E*, f_b, ...
  double separation_time_s = 2.0e-6;  ///< tau of the separation damping (see above)
  /// The largest h_min [m]: how far the ring can leave the liner (the cycle: its back
  /// clearance in the groove). A separating dh_min/dt is cut smoothly to 0 over the upper half
  /// of it (see "Travel limit" above); infinity: none.
  double max_separation_m = std::numeric_limits<double>::infinity();
  double friction_velocity_m_s = 0.01;
};

struct RingFilmInputs {
  /// Nominal separation of the mean planes at the thinnest point [m]; film_rates: the state
  /// (may be <= 0 deep in asperity contact); solve_ring_film: a first guess (0: none).
  double h_min_m = 0.0;
  double twist_rad = 0.0;
  double sliding_velocity_m_s = 0.0;  ///< U: ring relative to liner, up +
  double p_above_Pa = 0.0;            ///< gas at the face's top edge
  double p_below_Pa = 0.0;            ///< gas at the face's bottom edge
  double radial_load_N_per_m = 0.0;   ///< W = q_t - q_in
  double viscosity_Pa_s = 0.0;
  double supply_film_m = std::numeric_limits<double>::infinity();  ///< oil ahead; inf: flooded
  double squeeze_velocity_m_s = 0.0;  ///< solve_ring_film only: dh_min/dt held (0: steady)
};

struct RingFilmResult {
  double h_min_m = 0.0;
  double dh_min_dt_m_s = 0.0;                  ///< the state's rate (film_rates) or the input
  double hydrodynamic_load_N_per_m = 0.0;      ///< W_film
  double asperity_load_N_per_m = 0.0;          ///< W_asperity
  double hydrodynamic_centre_z_m = 0.0;        ///< section z [m] (the contact point if no load)
  double asperity_centre_z_m = 0.0;            ///< section z [m]
  double load_centre_z_m = 0.0;                ///< of W_film + W_asperity
  double hydrodynamic_friction_N_per_m = 0.0;  ///< shear on the face, up +
  double boundary_friction_N_per_m = 0.0;      ///< f_b W_a, opposing U
  double pressure_axial_N_per_m = 0.0;         ///< film pressure on the inclined face, up +
  double separation_damping_N_per_m = 0.0;     ///< -c max(V, 0) of film_rates (see above)
  double wetted_width_m = 0.0;
  double rupture_z_m = std::numeric_limits<double>::quiet_NaN();  ///< cavitation point
  double inlet_z_m = 0.0;
  double min_gap_z_m = 0.0;
  double film_left_on_liner_m = 0.0;  ///< oil the ring leaves behind (its flux / |U|)
  bool starved = false;
  bool relaxed = false;         ///< the separation damping carries > 1 % of W (see above)
  bool travel_limited = false;  ///< the separating rate cut by max_separation_m (see above)
  bool no_equilibrium = false;  ///< solve_ring_film: W not reached in [-3, 1e4] sigma
  int iterations = 0;           ///< active-set steps in total
  [[nodiscard]] double friction_N_per_m() const {
    return hydrodynamic_friction_N_per_m + boundary_friction_N_per_m;
  }
  /// Power lost to friction per unit circumference, -F U [W/m] (>= 0 when F opposes U).
  [[nodiscard]] double friction_power_W_per_m(double U) const { return -friction_N_per_m() * U; }
};

class RingFilm {
 public:
  /// Throws std::invalid_argument for an invalid profile or parameters.
  RingFilm(const FaceProfile& profile, const RingFilmParameters& p);

  /// The state formulation: dh_min/dt that balances the load at the given h_min. A call with
  /// the same inputs as one of the last two returns its result (no solve).
  RingFilmResult film_rates(const RingFilmInputs& in);
  /// Quasi-static: h_min [in -3 sigma ... 1e4 sigma] at which the film with the given dh_min/dt
  /// and the asperities carry W (bracketing, then Illinois regula falsi on asinh(h_min /
  /// sigma), started from in.h_min_m or the last solution).
  RingFilmResult solve_quasi_static(const RingFilmInputs& in);

  [[nodiscard]] const FaceProfile& profile() const { return profile_; }
  [[nodiscard]] const RingFilmParameters& parameters() const { return p_; }
  [[nodiscard]] ReynoldsFilm& film() { return film_; }

 private:
  FilmFlow flow(const RingFilmInputs& in) const;
  AsperityLoad asperity_shifted(double dh, bool derivative = false);
  // The asperity load of the current set_gap(): from the table below when the twist is the
  // table's, else asperity_shifted(0) (and the table starts over for the new twist).
  AsperityLoad asperity_now();
  // The table node j (lambda = kAsperityTableMin + j kAsperityTableStep), computed on first use.
  struct AsperityNode {
    double load = 0.0, dload = 0.0, moment = 0.0, dmoment = 0.0;  // d/dlambda
    int generation = -1;
  };
  const AsperityNode& asperity_node(int j);
  RingFilmResult assemble(const RingFilmInputs& in, const FilmSolution& s, const AsperityLoad& a,
                          double h) const;

  FaceProfile profile_;
  RingFilmParameters p_;
  ReynoldsFilm film_;
  double last_h_ = 0.0;
  std::vector<double> shifted_;
  // The asperity load and moment against lambda = h_min / sigma at one twist: cubic Hermite
  // between nodes with the exact slopes (asperity_line_load's derivatives); the line load of
  // the face's nodes costs ~65 F evaluations, the table 2 nodes' lookups (docs/lubrication.md
  // "Cost"; tests/ringgas/lubrication_ring_film_test.cpp checks it against the exact load).
  std::vector<AsperityNode> asperity_table_;
  int asperity_generation_ = 0;
  double asperity_twist_ = std::numeric_limits<double>::quiet_NaN();
  // film_rates() of the same inputs as one of the last two calls returns its result (the
  // Jacobian's columns alternate between the unperturbed inputs and a perturbed state).
  int have_ = 0, newest_ = 0;
  RingFilmInputs last_in_[2];
  RingFilmResult last_out_[2];
};

/// film.film_rates(in).
RingFilmResult film_rates(RingFilm& film, const RingFilmInputs& in);
/// film.solve_quasi_static(in).
RingFilmResult solve_ring_film(RingFilm& film, const RingFilmInputs& in);

}  // namespace ringtwist::ringgas::lube
