#pragma once
// The ring pack as an ODE system (SPEC 4): the gas network of the pack's volumes and paths, and
// per ring its loads, flow areas and (no-twist rings) axial motion. The cycle solver
// (cycle_solver.hpp) integrates it with CVODE.
//
// State layout (PackStateLayout): the gas network first (per volume its mass, and its pressure
// if adiabatic; then per path the cumulative masses forward and backward, running integrals that
// no right-hand side depends on), then per no-twist ring its position x above the lower flank
// [m] and velocity v [m/s] relative to the groove, then (lubrication on) per ring its face's
// oil film y = h_min / sigma (docs/lubrication.md; with the staggered film, the default, held
// constant during a run and stored at its end: the films' own steps carry them, film_track.hpp).
//
// No-twist rings carry a discrete seat (floating, on the lower flank, on the upper flank); root
// functions locate impacts (restitution v+ = -e v-, Eq. 16; below kStickVelocity_m_s the ring
// stays seated) and lift-off (the net force pulling away exceeds the adhesion, Eq. 15).
#include <limits>
#include <string>
#include <vector>

#include "ringgas/engine_case.hpp"
#include <memory>

#include "ringgas/gas_network.hpp"
#include "ringgas/lubrication/film_track.hpp"
#include "ringgas/lubrication/ring_film.hpp"
#include "ringgas/ode_integrator.hpp"
#include "ringgas/ring_dynamics.hpp"
#include "ringgas/ring_face_loads.hpp"

namespace ringtwist::ringgas {

inline constexpr double kStickVelocity_m_s = 1e-3;

enum class Seat { Floating, Lower, Upper };

/// Where each part of the state lives.
struct PackStateLayout {
  int size = 0;              ///< all components
  int network_size = 0;      ///< [0, network_size): the gas network's state
  int first_cumulative = 0;  ///< [first_cumulative, network_size): cumulative path masses
  std::vector<int> ring_position;  ///< per ring: index of x (v at +1), -1 for twist rings
  /// Per ring: index of the face's oil film y = h_min / sigma (lubrication), -1 without.
  std::vector<int> ring_film;
  [[nodiscard]] bool has_motion(std::size_t ring) const { return ring_position[ring] >= 0; }
  [[nodiscard]] bool has_film(std::size_t ring) const {
    return !ring_film.empty() && ring_film[ring] >= 0;
  }
  [[nodiscard]] int position(std::size_t ring) const { return ring_position[ring]; }
  [[nodiscard]] int velocity(std::size_t ring) const { return ring_position[ring] + 1; }
};

/// Loads and flow areas of one ring at one instant.
struct RingState {
  double position_m = 0.0;  ///< no-twist: x; twist: scaled area ratio (Eq. 84)
  double axial_force_N = 0.0;
  double twisting_moment_Nm = 0.0;
  double area_above_m2 = 0.0;
  double area_below_m2 = 0.0;
  double collapse_area_m2 = 0.0;
  /// Face path's light gap in a distorted bore (area matrices' area_face_m2 at (F, M); 0 in a
  /// round bore). The face path's area is collapse_area_m2 + face_gap_area_m2.
  double face_gap_area_m2 = 0.0;
  bool clamped = false;  ///< (F, M) outside the area matrices
  double friction_N = 0.0;  ///< liner friction on the ring, up + (Eq. 12-13 or the film's)
  double sliding_velocity_m_s = 0.0;  ///< ring relative to the liner, up +
  // With lubrication (0 without):
  double film_h_min_m = 0.0;              ///< nominal minimum separation
  double film_hydrodynamic_load_N_m = 0.0;  ///< per unit circumference
  double film_asperity_load_N_m = 0.0;
  double film_wetted_width_m = 0.0;
};

/// An impact of a no-twist ring on a flank (Eq. 16).
struct ImpactEvent {
  int ring = 0;
  double crank_angle_deg = 0.0;
  bool lower_flank = true;
  double velocity_before_m_s = 0.0;  ///< relative to the groove, up positive
  double velocity_after_m_s = 0.0;   ///< -e x before, or 0 when the ring stays seated
  bool seated = false;
};

/// Everything about one ring that the right-hand side needs.
struct PackRing {
  const RingInPack* spec = nullptr;
  RingSectionGeometry geometry;
  FaceLoadResponse face_loads;  ///< per unit pressure of each volume
  double clearance_m = 0.0;     ///< d_gr
  double throat_top_m = 0.0;    ///< flow length of the upper flank when flat (inner corner)
  double throat_bottom_m = 0.0;
  double tension_pressure_Pa = 0.0;    ///< p_RT = 2 F_t / (D h)
  double tension_line_load_N_m = 0.0;  ///< q_t = p_RT h = 2 F_t / D
  FlankFilm lower_film, upper_film;    ///< Eq. 14, 15
  double contact_lever_m = 0.0;        ///< liner contact radius - centroid radius
  double I_zz_m4 = 0.0, centroid_radius_m = 0.0;
  double contact_line_m = 0.0;  ///< length of the liner contact line (arc x contact radius)
  std::shared_ptr<lube::RingFilm> film;  ///< the face's oil film (lubrication on)
  double roughness_m = 0.0;              ///< combined sigma of the film
  int above = 0, behind = 0, below = 0;  ///< network nodes
  int path_upper = 0, path_lower = 0, path_gap = 0, path_collapse = 0;
};

class PackModel : public OdeSystem {
 public:
  /// `e` and `chamber` must outlive the model. Throws std::invalid_argument for a section the
  /// face-load model cannot split.
  PackModel(const EngineCase& e, const PressureTrace& chamber);

  [[nodiscard]] int size() const override { return layout_.size; }
  [[nodiscard]] std::vector<int> quadrature_components() const override;
  [[nodiscard]] int root_count() const override { return 2 * static_cast<int>(rings_.size()); }
  bool rhs(double t, const double* y, double* dydt) override;
  void roots(double t, const double* y, double* g) override;
  bool on_roots(double t, std::vector<double>& y, const std::vector<int>& fired) override;
  /// The staggered films (lubrication.staggered_film, film_track.hpp): a step end samples the
  /// films' inputs (their nodes are made as evaluate() first asks past the last one); a
  /// restart after an event keeps the films and samples the state after it; the first restart
  /// after restart_films() (a run's start) starts them from the state's h_min.
  void after_step(double t, const double* y) override;
  void on_restart(double t, const double* y) override;
  /// The staggered films' h_min / sigma at t into y's film components (their CVODE
  /// components stay constant between restarts: the cycle solver stores them at a cycle's
  /// end). Nothing without staggered films.
  void store_film_states(double t, std::vector<double>& y) const;
  /// The next restart starts the staggered films from the state (a new run, e.g. a cycle's
  /// start, whatever its time).
  void restart_films();

  /// Derivatives (if dydt), path flows [kg/s] (if mdot) and the rings' loads (if rs) at time t
  /// [s] after TDC of intake.
  /// `motion_only`: only the seated no-twist rings' forces (what roots() needs: the twist rings
  /// and floating rings, and their oil films, are skipped).
  void evaluate(double t, const double* y, double* dydt, std::vector<double>* mdot,
                std::vector<RingState>* rs, bool motion_only = false);

  /// Volumes at crankcase pressure, the top land at the chamber's, no-twist rings seated on the
  /// flank their initial force pushes them to.
  std::vector<double> initial_state();
  [[nodiscard]] std::vector<double> absolute_tolerances(double rel) const;

  [[nodiscard]] const PackStateLayout& layout() const { return layout_; }
  [[nodiscard]] const GasNetwork& network() const { return net_; }
  [[nodiscard]] int chamber_path() const { return path_chamber_; }
  [[nodiscard]] int chamber_node() const { return chamber_; }
  [[nodiscard]] int crankcase_node() const { return crankcase_; }
  [[nodiscard]] const std::vector<PackRing>& rings() const { return rings_; }
  [[nodiscard]] double omega() const { return omega_; }
  [[nodiscard]] std::vector<ImpactEvent>& impacts() { return impacts_; }
  /// Pressure of every network node at the last evaluate() [Pa].
  [[nodiscard]] const std::vector<double>& node_pressures() const { return p_; }
  [[nodiscard]] const std::vector<Seat>& seats() const { return seat_; }
  /// Sets the no-twist rings' seats (a warm start from another point's periodic state).
  void set_seats(const std::vector<Seat>& seats);

 private:
  void set_geometry(PackRing& pr, std::size_t k);
  /// The face film's inputs of ring k with the piston at `s_m` from TDC (the liner's
  /// temperature there sets the viscosity), sliding at `sliding_m_s` (up +), the lands'
  /// pressures and the radial load W = q_t - q_in.
  lube::RingFilmInputs film_inputs(std::size_t k, double s_m, double sliding_m_s,
                                   double h_min_m, double p_above_Pa, double p_below_Pa,
                                   double radial_load_N_per_m);

  // Per ring: the oil viscosity at the last liner position (film_inputs()), and the film's
  // last result with the time it was computed for (roots() reuses it, see evaluate()).
  struct FilmMemory {
    double x_m = std::numeric_limits<double>::quiet_NaN(), viscosity_Pa_s = 0.0;
    double t = std::numeric_limits<double>::quiet_NaN();
    lube::RingFilmResult result;
  };
  std::vector<FilmMemory> film_memory_;
  void forget_film_results();  ///< the state was changed (an event, a start): no reuse

  // Staggered films (film_track.hpp): per ring its track and the last samples of its inputs
  // at step ends (t, p above, p below, W, the ring's groove velocity).
  struct FilmSample {
    double t = 0.0, p_above_Pa = 0.0, p_below_Pa = 0.0, load_N_per_m = 0.0, v_ring_m_s = 0.0;
  };
  bool staggered_ = false;
  double film_step_s_ = 0.0, film_kept_s_ = 0.0;
  double restart_t_ = -1.0;  // the last restart's time
  std::vector<lube::FilmTrack> tracks_;
  std::vector<std::vector<FilmSample>> samples_;
  std::vector<double> sample_boundary_p_, sample_p_, sample_T_;  // sample_films()' workspace
  void sample_films(double t, const double* y);
  lube::RingFilmInputs predicted_film_inputs(std::size_t k, double t);
  void extend_film(std::size_t k, double t_ahead);
  [[nodiscard]] bool film_tracked(std::size_t k, double t) const;
  [[noreturn]] void film_failed(std::size_t k, double t, double h_min_m,
                                const std::exception& ex) const;

  const EngineCase& e_;
  const PressureTrace& chamber_trace_;
  lube::LinerTemperatureProfile liner_temperature_;
  GasNetwork net_;
  PackStateLayout layout_;
  double omega_ = 0.0;
  int top_land_ = 0, chamber_ = 0, crankcase_ = 0, path_chamber_ = 0;
  std::vector<int> behind_, land_;
  std::vector<PackRing> rings_;
  std::vector<Seat> seat_;
  std::vector<double> boundary_p_, p_, T_, area_, flow_, last_force_, scratch_;
  std::vector<ImpactEvent> impacts_;
};

}  // namespace ringtwist::ringgas
