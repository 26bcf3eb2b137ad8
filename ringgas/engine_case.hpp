#pragma once
// An engine operating point with its ring pack (SPEC 4.2): everything the cycle solver needs,
// in SI units.
//
// Volumes (each at constant volume and temperature, Eq. 8): the top land (crevice above the top
// ring), behind each ring (its groove), and the lands between rings. The chamber pressure is a
// trace, the crankcase a constant. Paths: chamber <-> top land (the top-land clearance), and per
// ring: over its upper flank (land above <-> groove), under its lower flank (groove <-> land
// below), through its end gap and, when it collapses, past its face (land above <-> land below).
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "mesh/ring_case.hpp"
#include "ringgas/area_interpolation.hpp"
#include "ringgas/chamber_model.hpp"
#include "ringgas/lubrication/liner_temperature.hpp"
#include "ringgas/lubrication/oil_viscosity.hpp"
#include "ringgas/lubrication/reynolds_film.hpp"
#include "ringgas/orifice_flow.hpp"
#include "ringgas/piston_kinematics.hpp"
#include "ringgas/pressure_trace.hpp"

namespace ringtwist::ringgas {

enum class RingMode {
  NoTwist,  ///< axial dynamics (Eq. 9-16): position x in the groove, flow areas from x
  Twist,    ///< quasi-static twisted ring: areas from its area matrices at (F, M) (Eq. 45)
};

struct RingInPack {
  std::string name;
  RingMode mode = RingMode::NoTwist;
  mesh::RingCase ring;  ///< section, material, tension, groove, bore
  double mass_kg = 0.0;
  double end_gap_area_m2 = 0.0;
  double groove_volume_m3 = 0.0;  ///< behind the ring
  double groove_temperature_K = 400.0;
  double land_below_volume_m3 = 0.0;  ///< the land under this ring (unused for the last)
  double land_below_temperature_K = 400.0;
  /// Piston diameter of the land under this ring: the outer edge of the groove's lower flank
  /// (and of the next groove's upper flank) [m]. 0: the top land's (land_diameters()).
  double land_below_diameter_m = 0.0;
  /// Width of the seal band at a flank's outer edge across which the gas pressure falls from
  /// the land's to the groove's (ring_face_loads.hpp) [m]. The default, 0.75 mm, puts the top
  /// ring's collapse of the shipped 5.4 L V8 where the seed finds it (docs/model.md).
  double seal_band_width_m = 0.75e-3;
  /// Groove position below the top ring's [m]: where on the liner (and so at which liner
  /// temperature) the ring runs (lubrication).
  double depth_below_top_ring_m = 0.0;
  /// The running face of the oil film (lubrication, ringgas/lubrication/face_profile.hpp): its
  /// edges rounded with this radius [m]; with face_land_width_m > 0 the face touches the bore
  /// only on a centred land of that axial width [m], the film on it alone (the rails of a
  /// multi-piece oil ring, whose lumped section has one flat face the height of the ring: give
  /// the rails' summed width).
  double face_edge_radius_m = 0.0;
  double face_land_width_m = 0.0;
  double restitution = 0.3;      ///< Eq. 16, in [0, 1]
  double squeeze_factor = 0.0;   ///< f_s of Eq. 14, in [0, 1]
  double adhesion_factor = 0.0;  ///< f_a of Eq. 15, in [0, 1]
  double min_film_m = 1e-6;      ///< film thickness at contact for Eq. 14
  /// Required in twist mode; shared between operating points (and threads) of a study.
  std::shared_ptr<const AreaTable> areas;
};

struct CycleOptions {
  /// Cycle-to-cycle change of the volume pressures over the peak chamber pressure (ring
  /// positions: 1 % of their clearance, cycle_solver.hpp).
  double convergence_tolerance = 1e-4;
  int max_cycles = 40;
  double output_step_deg = 0.5;
  double relative_tolerance = 1e-6;  ///< CVODE
  double max_step_deg = 1.0;         ///< CVODE step limit (resolves the pressure trace)
};

/// Ring-face lubrication (ringgas/lubrication, docs/lubrication.md): when enabled every ring's
/// face carries a Reynolds film with asperity contact, integrated with the cycle (one state per
/// ring), and its friction replaces the empirical Eq. 12-13.
struct LubricationCase {
  bool enabled = false;
  lube::VogelConstants oil = lube::vogel_constants(lube::OilGrade::SAE30);
  /// Liner temperature from the top ring's TDC position down [m, K]; empty: 430 K at TDC to
  /// 370 K one stroke below (docs/lubrication.md).
  lube::LinerTemperatureProfile liner_temperature;
  double ring_roughness_m = 0.2e-6, liner_roughness_m = 0.3e-6;        ///< RMS (combined: root sum)
  double liner_youngs_modulus_Pa = 110e9, liner_poisson_ratio = 0.26;  ///< grey iron liner
  double boundary_friction = 0.1;                                      ///< f_b on the asperity load
  int cells = 32;  ///< finite volumes on a face (docs/lubrication.md "Cells")
  /// Graded cells (film_grid.hpp: toward where the face's gap changes fast, h_ref = sigma /
  /// 10, half the cells even) or equal ones.
  bool graded_grid = true;
  lube::CavitationCondition condition = lube::CavitationCondition::Reynolds;
  /// Oil on the liner ahead of every ring [m]; infinity: fully flooded (the seed).
  double supply_film_m = std::numeric_limits<double>::infinity();
  /// How the films' h_min is integrated with the cycle (docs/lubrication.md "Staggered film"):
  /// on its own crank-angle grid of film_step_deg with BDF2, the cycle's right-hand sides
  /// interpolating it (staggered, film_track.hpp), or as CVODE states solved in every
  /// right-hand side (monolithic: the reference, ~2.5x slower).
  bool staggered_film = true;
  double film_step_deg = 0.5;  ///< the staggered film's step [crank deg]
};

/// Where the chamber pressure comes from: a measured or simulated trace, used as is at any
/// operating point, or else the zero-dimensional cycle (chamber_model.hpp) run at the case's
/// speed and manifold pressure when a point is run (so a study can change both).
struct ChamberSource {
  std::optional<PressureTrace> measured;
  ChamberModelParameters model;
};

struct EngineCase {
  std::string name;
  CrankGeometry crank;
  double bore_m = 0.0;
  double speed_rpm = 0.0;
  double manifold_pressure_Pa = 101325.0;  ///< the load of the operating point (chamber model)
  GasProperties gas;
  ChamberSource chamber;
  double chamber_gas_temperature_K = 450.0;  ///< of gas entering the top land from the chamber
  double crankcase_pressure_Pa = 101325.0;
  double crankcase_temperature_K = 360.0;
  double top_land_volume_m3 = 0.0;
  double top_land_temperature_K = 450.0;
  /// chamber <-> top land (top-land clearance annulus); 0: sealed, no gas passes between the
  /// chamber and the pack (a check of transients' mass bookkeeping)
  double top_land_flow_area_m2 = 0.0;
  /// Piston diameter of the top land: the outer edge of the top groove's upper flank [m].
  /// 0: the land whose clearance annulus is top_land_flow_area_m2 (land_diameters()).
  double top_land_diameter_m = 0.0;
  double oil_viscosity_Pa_s = 0.01;  ///< Eq. 12-14 (and the flank films with lubrication on)
  LubricationCase lubrication;
  std::vector<RingInPack> rings;  ///< 1 to 3, top first
  CycleOptions cycle;
};

/// The chamber pressure over the cycle at the case's operating point: the measured trace (then
/// only `trace` and the peak are set; intake_air_mass_kg is 0, unknown) or the chamber model's
/// cycle. Throws as run_chamber_model().
ChamberCycle chamber_cycle(const EngineCase& e);

/// Manifold pressure [Pa] of a manifold vacuum [inHg] below the standard atmosphere.
inline constexpr double kInHg_Pa = 3386.389;
inline double manifold_pressure_from_vacuum_Pa(double vacuum_inHg) {
  return 101325.0 - vacuum_inHg * kInHg_Pa;
}

/// Piston land diameters [m] from the top land down: [0] the top land, [k + 1] the land under
/// ring k. Where a case gives 0: the top land's clearance is its flow area over pi x bore, and
/// every other land takes the top land's diameter.
std::vector<double> land_diameters(const EngineCase& e);

/// Throws std::invalid_argument naming the field (e.g. "rings[1].mass_g") and allowed range.
void validate(const EngineCase& e);

}  // namespace ringtwist::ringgas
