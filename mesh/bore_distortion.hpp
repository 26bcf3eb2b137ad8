#pragma once
// A bore that is not round (assembly and thermal distortion): the bore radius at the ring's
// angle theta (0 opposite the end gap, pi at the gap) is the round bore's D/2 plus a deviation
// delta(theta), positive where the bore recedes from the ring (docs/model.md, "Bore
// distortion"). delta is the sum of
// - Fourier terms a_k cos(k theta - phase_k) (order k >= 0, a_k >= 0), and
// - a measured table of deviations at angles 0 = theta_0 < ... < theta_n = 2 pi (the last row
//   repeats the first), interpolated linearly, periodic.
// An empty distortion is the round bore.
#include <string>
#include <vector>

namespace ringtwist::mesh {

struct BoreHarmonic {
  int order = 0;             ///< k: 0 a uniform change of the radius, 2 oval, 3 trefoil, ...
  double amplitude_m = 0.0;  ///< a_k >= 0
  double phase_rad = 0.0;    ///< the term is a_k cos(k theta - phase)
};

struct BoreDistortion {
  std::vector<BoreHarmonic> harmonics;
  /// Measured deviations (both empty: none); angles in [0, 2 pi], first 0, last 2 pi.
  std::vector<double> measured_angle_rad, measured_deviation_m;
  std::string measured_file;  ///< where the table came from (messages only)

  [[nodiscard]] bool empty() const { return harmonics.empty() && measured_angle_rad.empty(); }
};

/// Limits of a distortion (docs/case_files.md). Orders above kMaxBoreOrder are shorter than
/// the ring's section height times ~20 at a 90 mm bore and beyond what a real bore shows
/// (orders 2-4 dominate; measured spectra end near 12); each order needs
/// kSectionsPerBoreOrder sections of the half ring (12 per wavelength on average).
inline constexpr int kMaxBoreOrder = 24;
inline constexpr int kSectionsPerBoreOrder = 6;
/// Largest deviation of any one term or table entry [m]; the sum of all is further limited
/// by the ring's radial room behind it (validate()).
inline constexpr double kMaxBoreDeviation_m = 0.5e-3;
/// A measured table counts as even in theta (symmetric about theta = 0) when its values at
/// theta and -theta differ by at most this [m].
inline constexpr double kBoreSymmetryTolerance_m = 1e-9;

/// delta(theta) [m]; theta in radians, any value (periodic).
double bore_deviation_m(const BoreDistortion& d, double theta_rad);

/// The largest |delta| the distortion can reach: sum of the amplitudes plus the table's
/// largest |value| [m].
double bore_deviation_bound_m(const BoreDistortion& d);

/// Whether delta(theta) = delta(-theta): every Fourier term of order >= 1 has phase 0 or pi
/// (to 1e-12 rad), and the measured table (if any) is even to kBoreSymmetryTolerance_m at its
/// own angles and their mirror images. Then the half ring with symmetry at theta = 0 is exact.
bool bore_distortion_symmetric(const BoreDistortion& d);

/// Throws CaseError naming the case-file field ("bore.distortion[2].order",
/// "bore.radius_csv") for orders outside [0, kMaxBoreOrder] or above what `sections` resolve,
/// amplitudes outside [0, kMaxBoreDeviation_m], non-finite phases, a malformed table, or a
/// total deviation bound of `radial_room_m` or more (the ring would reach its groove root,
/// which the model does not have as a contact).
void validate_bore_distortion(const BoreDistortion& d, int sections, double radial_room_m);

}  // namespace ringtwist::mesh
