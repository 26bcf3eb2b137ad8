#pragma once
// Slider-crank kinematics of the piston (SPEC 4.1; the seed's Eq. 1-3 drop the square on L/r).
//
//   s(theta) = r (1 - cos theta) + L (1 - sqrt(1 - lambda^2 sin^2 theta)),  lambda = r / L
// is the piston's distance below TDC [m]; theta the crank angle [rad], 0 at TDC (start of
// intake). Derivatives are taken with respect to theta and, with a constant crank speed
// omega, ds/dt = omega ds/dtheta and d2s/dt2 = omega^2 d2s/dtheta2.
//
// The inertia force on a ring riding with the piston is +m d2s/dt2 along +z (up at TDC):
// the piston decelerates there and the ring, in the piston's frame, is thrown up.
namespace ringtwist::ringgas {

struct CrankGeometry {
  double crank_radius_m = 0.0;  ///< r = stroke / 2
  double rod_length_m = 0.0;    ///< L (> r)
};

/// Throws std::invalid_argument unless 0 < r < L.
void validate(const CrankGeometry& g);

double piston_distance_m(const CrankGeometry& g, double theta_rad);   ///< s
double piston_distance_d1(const CrankGeometry& g, double theta_rad);  ///< ds/dtheta [m/rad]
double piston_distance_d2(const CrankGeometry& g, double theta_rad);  ///< d2s/dtheta2 [m/rad^2]

}  // namespace ringtwist::ringgas
