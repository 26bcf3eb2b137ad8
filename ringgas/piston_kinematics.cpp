#include "ringgas/piston_kinematics.hpp"

#include <cmath>
#include <stdexcept>

namespace ringtwist::ringgas {

void validate(const CrankGeometry& g) {
  if (!(g.crank_radius_m > 0.0) || !(g.rod_length_m > g.crank_radius_m))
    throw std::invalid_argument("crank: need 0 < crank radius (stroke/2) < rod length");
}

double piston_distance_m(const CrankGeometry& g, double t) {
  const double r = g.crank_radius_m, L = g.rod_length_m, lam = r / L, s = std::sin(t);
  return r * (1.0 - std::cos(t)) + L * (1.0 - std::sqrt(1.0 - lam * lam * s * s));
}

double piston_distance_d1(const CrankGeometry& g, double t) {
  const double r = g.crank_radius_m, lam = r / g.rod_length_m, s = std::sin(t), c = std::cos(t);
  return r * s + r * lam * s * c / std::sqrt(1.0 - lam * lam * s * s);
}

double piston_distance_d2(const CrankGeometry& g, double t) {
  const double r = g.crank_radius_m, lam = r / g.rod_length_m, s = std::sin(t), c = std::cos(t);
  const double q = 1.0 - lam * lam * s * s;
  // d/dtheta [lambda s c / sqrt(q)] = lambda [cos(2 theta) q + lambda^2 s^2 c^2] / q^(3/2)
  return r * c + r * lam * ((c * c - s * s) * q + lam * lam * s * s * c * c) / (q * std::sqrt(q));
}

}  // namespace ringtwist::ringgas
