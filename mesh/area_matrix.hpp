#pragma once
// The gas-flow area matrices (SPEC 3.6, seed Fig. 80-81): area above and below the ring over
// a grid of total axial force F x total twisting moment M.
//
// The sweep solves every load pair from its neighbour's contact state, which keeps the
// active-set iterations short: first the column of the first moment (the "spine", force after
// force), then every force row from its spine cell on, moment after moment. The threads, each
// with its own RingModel, take whole rows in turn; a row resets its model's solver first, so
// that its results depend on nothing but the row: the matrices are the same bits for any
// number of threads (tests/mesh/area_matrix_test.cpp).
#include <atomic>
#include <functional>
#include <vector>

#include "mesh/ring_case.hpp"

namespace ringtwist::mesh {

struct AreaMatrices {
  std::vector<double> axial_force_N;
  std::vector<double> twisting_moment_Nm;
  std::vector<std::vector<double>> area_above_m2;  ///< [i][j]: force i, moment j
  std::vector<std::vector<double>> area_below_m2;
  /// Face path (the light gap a distorted bore leaves between face and liner, times the arc,
  /// whole ring) at (i, j); all 0 in a round bore. Read as zeros from files without it.
  std::vector<std::vector<double>> area_face_m2;
  std::vector<std::vector<char>> floating;  ///< no flank contact at (i, j)
  /// Deepest corner sinking into a flank or the bore at (i, j) [m] (the penalty contact's
  /// error; RingModel refuses more than 10 % of the side clearance). Empty when read from a file.
  std::vector<std::vector<double>> penetration_m;
  double max_penetration_m = 0.0;  ///< over the grid
  double side_clearance_m = 0.0;
  double throat_circumference_m = 0.0;  ///< 2 theta_end x inner-corner radius: seated area / d_gr
  /// Static twist of the ring seated on its lower flank (RingModel::seat, docs/model.md), mean
  /// over the circumference weighted by arc [rad]; NaN when read from a file written before
  /// the seated state existed (its "static_twist_mean_rad" was the free ring's: see below).
  double static_twist_mean_rad = 0.0;
  double static_twist_free_mean_rad = 0.0;  ///< the same of the free (floating) inserted ring
  /// Per section, theta in [0, theta_end] and the seated and free twists [rad]. Empty when
  /// read from a file without them.
  std::vector<double> static_twist_theta_rad, static_twist_rad, static_twist_free_rad;
  /// The seated ring against its bore (docs/model.md, "Bore distortion"): per section the
  /// bore's deviation from round and the light gap [m] (same theta as static_twist_theta_rad;
  /// empty when read from a file without them), the largest gap and the arc where the face
  /// fails to conform (light gap above kLightGapResolution_m, whole ring) [rad].
  std::vector<double> bore_deviation_m, light_gap_m;
  double max_light_gap_m = 0.0, nonconforming_arc_rad = 0.0;
  bool whole_ring = false;  ///< the sections span the whole ring (theta < 0 too)
  long contact_iterations = 0;          ///< total over the sweep (the same for any thread count)
};

/// Called with (load cases done, total) from worker threads; must be thread-safe.
using ProgressFn = std::function<void(int, int)>;

/// Computes both matrices. threads <= 0: use the hardware concurrency.
AreaMatrices compute_area_matrices(const RingCase& c, int threads = 0,
                                   const ProgressFn& progress = {});

}  // namespace ringtwist::mesh
