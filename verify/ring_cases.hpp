#pragma once
// SPEC 6.2-6.5: rings of straight Timoshenko elements against closed forms.
//
// Where the N-gon has an exact answer (uniform twist and uniform expansion of a closed ring,
// factor (pi/N)/sin(pi/N)) the comparison is to round-off. Elsewhere the reference is the
// limit the straight-element polygon converges to: Castigliano's theorem with the uncoupled
// strain energy of bending, stretching and shear,
//   U = integral (M^2/(2EI) + N^2/(2EA) + V^2/(2 G A_s)) R dtheta,
// which differs from the thick curved-beam (Roark) formulas by terms of order
// alpha = I/(A R^2) and beta = E I/(G A_s R^2). The discretisation error then falls as c/N^2
// (N elements on the full ring); the tolerance is kCurvedErrorConstant / N^2 and the observed
// order is reported as its own row.
#include <vector>

#include "fea/material.hpp"
#include "verify/ring_frame.hpp"
#include "verify/verification_case.hpp"

namespace ringtwist::verify {

/// c in the discretisation error bound c/N^2 for the curved problems. SPEC 6 expects
/// c ~ 4-8 for the element error; measured here (ringtwist verify, N = 360): 4.6 (out of
/// plane), 7.1 (gap change), 8.2 (diametral, delta_r at the gap), 9.7 (delta_r at pi/2),
/// 10.4 (Eq. 21 area, which adds the trapezoid rule and lumped nodal loads). 12 bounds them.
inline constexpr double kCurvedErrorConstant = 12.0;

/// The ring the verification runs on: a 90.2 mm-bore compression ring, 3.5 mm radial width,
/// 1.5 mm height, cast-iron-like E = 150 GPa, nu = 0.3.
struct VerificationRing {
  double radius_m = 0.5 * (90.2e-3 - 3.5e-3);
  RingSection symmetric = RingSection::rectangle(3.5e-3, 1.5e-3);
  fea::Material material{1.5e11, 0.3, 7200.0};
  int elements = 360;  ///< on the full ring (1 degree)

  /// The same section with a product of inertia I_rz = 0.3 sqrt(I_rr I_zz), so that its
  /// principal axes are rotated out of the ring plane.
  [[nodiscard]] RingSection asymmetric() const;
};

struct SplitRingRadialResult {
  double radial_at_quarter_m = 0.0;  ///< delta_r at theta = pi/2
  double radial_at_gap_m = 0.0;      ///< delta_r at theta = pi
  double extra_area_m2 = 0.0;        ///< 2 * integral delta_r R dtheta (Eq. 21)
  double gap_change_m = 0.0;         ///< opening of the end gap
};

struct DiametralResult {
  double along_m = 0.0;   ///< change of diameter along the loads (negative: shorter)
  double across_m = 0.0;  ///< change of diameter across the loads
};

// FE solutions for N elements on the full ring.
double closed_ring_twist_rad(const VerificationRing& ring, const RingSection& s, int N, double m_N);
double closed_ring_expansion_m(const VerificationRing& ring, int N, double q_N_per_m);
SplitRingRadialResult split_ring_radial(const VerificationRing& ring, int N, double q_N_per_m);
double split_ring_out_of_plane_m(const VerificationRing& ring, int N, double P_N);
DiametralResult diametral_loads(const VerificationRing& ring, int N, double P_N);

std::vector<CaseResult> ring_cases(const VerificationRing& ring = {});

}  // namespace ringtwist::verify
