#pragma once
// The oil film between a ring face and the liner: the axisymmetric Reynolds equation (seed
// Eq. 25-33) by finite volumes with a cavitation-complementarity solve.
//
// In the ring's frame the face is at rest and the liner slides by at -U, U the ring's velocity
// relative to the liner (up +); the film h(z, t) = h_min(t) + profile (face_profile.hpp). The
// volume flux per unit circumference, up + [m^2/s], and its conservation are
//   q = -h^3/(12 mu) dp/dz + u_m h,   u_m = -U/2,        dq/dz + dh/dt = 0,
// i.e. d/dz(h^3 dp/dz) = -6 mu U dh/dz + 12 mu dh_min/dt, the seed's Eq. 27 with x = z. The
// film's edges are the face's bottom and top edges, at the gas pressures there (the lands
// below and above the ring).
//
// Boundary conditions (seed Table 1):
// - Half-Sommerfeld: the full (Sommerfeld) solution with both edge pressures, negative gauge
//   parts cut to the cavity pressure (for a symmetric profile: p = P2 from the film's middle on).
// - Reynolds (default): the film ends where p falls to the cavity pressure with dp/dz = 0
//   (Table 1's "p = P2, dp/dx = 0"). Posed as the complementarity problem (Kostreva, Wear 1984;
//   Giacopini et al., J. Tribol. 2010): p >= p_c, g = (mass imbalance of the Reynolds operator)
//   >= 0, (p - p_c) g = 0 per cell, solved by a primal-dual active set (Hintermueller, Ito &
//   Kunisch, SIAM J. Optim. 2003) whose every step is one tridiagonal solve: an M-matrix, so the
//   iteration is finite and stays robust as the film thins to the roughness (the conductances
//   h^3 only rescale rows). The tridiagonal system of each run of free cells is solved in flux
//   form (the face fluxes follow from the run's first one by the cells' mass balances, the
//   pressures from the fluxes by running sums of the faces' resistances 1/K, the Couette
//   fluxes taken relative to that of the least gap): the same equations as the Thomas
//   algorithm's, without its chain of dependent divisions; a run whose resistances span more
//   than 1e10 (faces deep in asperity contact beside open ones) by Thomas. For a
//   given load the squeeze velocity is one more unknown, linear on each active set; a
//   bisection on it (the load is monotone in it) is the fallback.
// Cavity pressure: downstream of the minimum film (in the direction the liner carries the oil)
// the cavity is vented to the gas at the trailing edge, p_c = p_trailing; upstream (where only a
// separating squeeze can cavitate) p_c = min(p_top, p_bottom). At U = 0 the lower everywhere.
// So a face whose film only diverges (a taper face moving toward its contact edge) carries the
// trailing gas pressure and no hydrodynamic load (the seed's finding for its second ring).
// In a cavity the oil runs as streamers carried by the liner (Jakobsson-Floberg-Olsson): their
// fraction theta = h_c / h keeps the Couette flux u_m h_c of the film's end, h_c the gap where
// the film ruptured; they shear the face (Couette, theta mu U / h) but carry no pressure.
//
// Oil supply: fully flooded (the seed), or starved from a liner film h_oil ahead of the ring:
// the liner layer carries |U| h_oil into the gap; when the flooded film would take more, the
// inlet meniscus moves downstream to the point z_in where the film's inflow equals the supply
// (regula falsi on z_in; the cell that z_in cuts shrinks, so the solution is continuous in
// z_in). Upstream of z_in the face is dry at the leading gas pressure. A supply below the
// Couette flux of the smallest gap (h_oil < h_min / 2) fills the gap nowhere: no film, no
// shear, the layer passes.
//
// Discretisation: N cells on the face, equal or graded (film_grid.hpp); pressure at cell
// centres, conductances h^3 / (12 mu d) at the faces (h evaluated there, d the distance of the
// neighbouring centres), the Couette term as the exact difference u_m (h_hi - h_lo), the edge
// pressures half a cell from the first centres. The gap is linear
// between the 2N + 1 nodes (faces and centres); the Couette shear integrates 1/h (and the
// streamers' h_c/h^2) exactly on it, which matters at a taper's contact edge, where the gap
// doubles within a few um. Second order in the cell size for load and friction (tests:
// observed orders ~2 against closed forms).
//
// Loads are reported relative to the gas distribution the ring's face-load model already
// carries (ring_face_loads.hpp: p_top above the contact line z_split, p_bottom below):
//   W = integral over the face of (p - p_ref) dz   [N/m, the film pushes the ring inward]
// so that the radial balance reads W_film + W_asperity = q_t - q_in (ring tension's line load
// minus the net inward gas load on the section: the liner's share).
//
// Friction (seed Eq. 37-38) is the axial force of the film on the face per unit circumference,
// up + [N/m]: the face's shear stress integrated, -(mu U / h + (h/2) dp/dz), over the full film
// plus the streamers' Couette shear. The excess pressure on the inclined face adds
// -integral (p - p_ref) dh/dz dz axially (reported apart, pressure_axial_N_per_m).
//
// Rough surfaces (sigma > 0): the film uses the average gap of Patir & Cheng (J. Tribol. 100,
// 1978) for Gaussian heights of combined RMS roughness sigma,
//   h_T(h) = sigma [lambda Phi(lambda) + phi(lambda)],   lambda = h / sigma,
// h the nominal separation of the mean planes (it may go negative as the asperities carry the
// load), Phi and phi the normal distribution and density: h_T -> h for h >> sigma (by
// 3.8e-4 sigma at lambda = 3), > 0 always, and dh_T/dt = Phi(lambda) dh/dt is the squeeze term.
// The pressure and shear flow factors (phi_x, phi_s) are taken as 1 and 0 (they matter below
// film ratios of ~3, Patir & Cheng 1978-79; left for later). With sigma = 0 the surfaces are
// smooth (the closed-form tests) and h_min must be > 0.
//
// Performance: one object per ring keeps its grid, its sampled profile, the face's shape for
// the last twist and its workspace (no allocation per solve; not thread-safe per object). The
// active set of the last solve starts the next one: 1.0-1.2 steps per call over a cycle; a
// RingFilm::film_rates() call with 40 cells costs ~0.7-0.8 us (bench/lubrication_bench.cpp), a
// solve inside the coupled cycle ~11,000 instructions at 32 cells (docs/lubrication.md
// "Cost").
#include <limits>
#include <vector>

#include "ringgas/lubrication/face_profile.hpp"

namespace ringtwist::ringgas::lube {

enum class CavitationCondition { HalfSommerfeld, Reynolds };

/// Patir-Cheng average gap h_T of a nominal separation h [m] for Gaussian roughness sigma
/// [m] (see above; floored at 1e-6 sigma); sigma = 0: h.
double average_gap_m(double h_m, double sigma_m);

struct FilmFlow {
  double sliding_velocity_m_s = 0.0;  ///< U: the ring relative to the liner, up +
  double viscosity_Pa_s = 0.0;        ///< mu (> 0)
  double p_top_Pa = 0.0;              ///< gas at the face's top edge (the land above)
  double p_bottom_Pa = 0.0;           ///< gas at the face's bottom edge (the land below)
  /// z [m] above which the face-load model puts p_top on the face, below it p_bottom (the
  /// section's liner contact point).
  double reference_split_z_m = 0.0;
  CavitationCondition condition = CavitationCondition::Reynolds;
  /// Oil film on the liner ahead of the ring [m]; infinity: fully flooded.
  double supply_film_m = std::numeric_limits<double>::infinity();
};

struct FilmSolution {
  double load_N_per_m = 0.0;            ///< W = integral (p - p_ref) dz
  double load_moment_N = 0.0;           ///< integral z (p - p_ref) dz [N m / m]
  double squeeze_velocity_m_s = 0.0;    ///< dh_min/dt: given, or solved for a given load
  double couette_N_per_m = 0.0;         ///< axial shear force on the face, Couette part
  double poiseuille_N_per_m = 0.0;      ///< axial shear force on the face, -(1/2) int h dp/dz
  double pressure_axial_N_per_m = 0.0;  ///< -integral (p - p_ref) dh/dz dz
  double wetted_width_m = 0.0;          ///< length of the full film (p above the cavity's)
  double inlet_z_m = 0.0;               ///< where the film starts (the leading edge if flooded)
  double rupture_z_m = std::numeric_limits<double>::quiet_NaN();  ///< film end; NaN: none
  double flux_out_m2_s = 0.0;    ///< oil leaving at the trailing edge per circumference (>= 0)
  double max_pressure_Pa = 0.0;  ///< largest film pressure
  int iterations = 0;            ///< active-set steps (summed over the inlet search)
  bool starved = false;          ///< the inlet moved off the leading edge
  /// A load was asked for that the film cannot reach by any squeeze (no separation damping):
  /// its cells are all cavitated for separation and the load does not depend on dh/dt
  /// (squeeze_velocity_m_s is then +inf, the pressure that of the fully cavitated film).
  bool unbounded_separation = false;
  [[nodiscard]] double friction_N_per_m() const { return couette_N_per_m + poiseuille_N_per_m; }
  /// Centre of pressure [m], or `fallback` when the load is negligible.
  [[nodiscard]] double load_centre_z_m(double fallback) const {
    return std::abs(load_N_per_m) > 1e-9 ? load_moment_N / load_N_per_m : fallback;
  }
};

class ReynoldsFilm {
 public:
  /// Throws std::invalid_argument for an invalid profile, fewer than 4 cells or sigma < 0.
  ReynoldsFilm(const FaceProfile& profile, int cells = 80, double roughness_sigma_m = 0.0);
  /// On the given cells (their N + 1 faces, increasing from the face's bottom to its top, e.g.
  /// film_cell_faces() of film_grid.hpp). Throws std::invalid_argument for fewer than 4 cells
  /// or faces that do not span the profile.
  ReynoldsFilm(const FaceProfile& profile, std::vector<double> cell_faces_z_m,
               double roughness_sigma_m);

  /// The film for the next solves: smallest nominal gap h_min [m] (> 0 for smooth surfaces,
  /// any finite value for rough ones) and the ring's twist [rad].
  void set_gap(double h_min_m, double twist_rad);

  /// Pressure for a given squeeze velocity dh_min/dt [m/s] (< 0 approaching).
  FilmSolution solve_with_squeeze(const FilmFlow& flow, double squeeze_velocity_m_s);
  /// Pressure and squeeze velocity V for which W_film(V) - c max(V, 0) = load_N_per_m, c =
  /// `separation_damping` [N s/m^2] >= 0 (ring_film.hpp: a regularisation that keeps V finite
  /// where the film cannot resist separation; 0: none).
  FilmSolution solve_with_load(const FilmFlow& flow, double load_N_per_m,
                               double separation_damping = 0.0);

  /// average_gap_m(h_m, sigma) of this film's roughness from the table set_gap() uses (within
  /// 1e-9 sigma).
  [[nodiscard]] double average_gap_of(double h_m) const;
  [[nodiscard]] int cells() const { return n_; }
  /// The widest cell [m] (all of them on a uniform grid).
  [[nodiscard]] double cell_width_m() const { return dz_; }
  [[nodiscard]] const std::vector<double>& cell_faces_z_m() const { return zf_; }
  [[nodiscard]] double bottom_z_m() const { return z0_; }
  [[nodiscard]] double top_z_m() const { return zf_.back(); }
  /// z of the smallest gap of the current set_gap() [m].
  [[nodiscard]] double min_gap_z_m() const { return z_min_; }
  [[nodiscard]] double h_min_m() const { return h_min_; }
  /// The film's gap (the average gap h_T when rough) at the 2N + 1 nodes (cell faces and
  /// centres, spacing dz/2, bottom first) [m].
  [[nodiscard]] const std::vector<double>& node_gap_m() const { return h_node_; }
  /// The nominal separation at the nodes [m] (the asperities' gap; = node_gap_m() if smooth).
  [[nodiscard]] const std::vector<double>& node_nominal_gap_m() const { return h_nom_; }
  [[nodiscard]] const std::vector<double>& node_z_m() const { return z_node_; }
  /// The face's shape above its smallest gap at the nodes for the current twist [m]: the
  /// nominal gap is h_min + node_shape_m()[k].
  [[nodiscard]] const std::vector<double>& node_shape_m() const { return shape_; }
  /// The twist of the current set_gap() [rad].
  [[nodiscard]] double twist_rad() const { return twist_; }
  /// Cell-centre pressures of the last solve [Pa] (dry cells at the leading gas pressure).
  [[nodiscard]] const std::vector<double>& pressure_Pa() const { return p_; }
  [[nodiscard]] const std::vector<double>& cell_centre_z_m() const { return zc_; }

 private:
  enum class Mode { Squeeze, Load };
  FilmSolution solve(const FilmFlow& flow, Mode mode, double value, double damping);
  // One solve with the inlet at z_in (flooded: the leading edge).
  FilmSolution solve_at_inlet(const FilmFlow& flow, Mode mode, double value, double damping,
                              double z_in, double& inflow);
  void prepare(const FilmFlow& flow, double z_in);
  void restore_cut_cell();  // the last solve's cut inlet cell back to the grid's
  int active_set(const FilmFlow& flow, Mode mode, double value, double damping, double& V,
                 bool& unbounded);
  template <bool kReynolds, bool kLoad>
  int active_set_impl(const FilmFlow& flow, double value, double damping, double& V,
                      bool& unbounded);
  FilmSolution post(const FilmFlow& flow, double V, double z_in, double& inflow);
  [[nodiscard]] double gap_at(double z) const;
  [[nodiscard]] int cell_at(double z) const;        // cell containing z (clamped)
  [[nodiscard]] int node_interval(double z) const;  // k: z_node_[k] <= z < z_node_[k + 1]
  static double inv_h(double h0, double h1, double L);
  static double inv_h_cell(double h0, double hc, double h1, double L);
  static double streamer_half(double h0, double h1, double h_c, double L);
  static double streamer_cell(double h0, double hc, double h1, double h_c, double L);
  [[nodiscard]] double gap_in(int k, double z) const;  // in node interval k
  template <class Piece>
  double sum_pieces(double za, double zb, Piece f) const;
  [[nodiscard]] double full_integral(double za, double zb) const;
  [[nodiscard]] double streamer_integral(double za, double zb, double h_c) const;
  static double streamer_piece(double h0, double h1, double h_c, double L);
  [[nodiscard]] int node_in(int k0, double z) const;
  template <class Piece>
  double sum_from(int k, double za, double zb, Piece f) const;
  [[nodiscard]] double dhT_at(double z) const;

  int n_ = 0;
  double sigma_ = 0.0;
  std::vector<double> zf_;  // cell faces
  double z0_ = 0.0, width_ = 0.0, dz_ = 0.0;  // dz_: the widest cell
  std::vector<double> z_node_, recess_node_, h_node_, h_nom_, dhT_node_;
  double h_min_ = 0.0, z_min_ = 0.0;
  double h_least_ = 0.0;  // the smallest of h_node_ (the flux form's reference gap)
  // The untwisted-or-twisted face shape above its minimum at the nodes, for twist_.
  std::vector<double> shape_;
  double twist_ = 0.0, shape_z_min_ = 0.0;
  bool gap_set_ = false;
  // Per solve (wet cells a_..b_; the rest dry).
  int a_ = 0, b_ = 0, cut_ = -1;
  double u_m_ = 0.0, p_lead_ = 0.0, p_bc_lo_ = 0.0, p_bc_hi_ = 0.0, dry_len_ = 0.0, dry_mom_ = 0.0;
  std::vector<double> zc_, lo_, hi_, w_, c_, hlo_, hhi_, hc_, K_, src_, bound_, sq_;
  std::vector<double> inv_12d_;  // 1 / (12 x the distance of the centres) at the inner faces
  std::vector<double> R_;        // 1 / K_ (the faces' resistances)
  std::vector<double> G_, G_inv_;  // set_gap(): h^3 / (12 d) at the inner faces, its inverse
  std::vector<double> crh_, crs_;  // active_set(): running sums of a run of free cells
  std::vector<double> cp_, pa_, pb_, p_;
  std::vector<char> cav_, cav_next_;
  std::vector<double> pe_;     // post(), Half-Sommerfeld: max(p, p_c)
  std::vector<char> hs_cav_;  // post(), Half-Sommerfeld: p < p_c
  std::vector<int> bucket_;    // cell_at(): the cell at the start of each equal bucket
  double bucket_scale_ = 0.0;  // buckets per metre
};

}  // namespace ringtwist::ringgas::lube
