#include "ringgas/ring_dynamics.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace ringtwist::ringgas {

double liner_friction_N(double D, double h, double mu, double p_net, double v_up) {
  if (p_net <= 0.0 || mu <= 0.0) return 0.0;
  const double magnitude =
      std::numbers::pi * D * h * 4.8 * std::sqrt(mu * std::abs(v_up) * p_net / 0.0254);
  return -magnitude * std::tanh(v_up / kFrictionVelocity_m_s);
}

double squeeze_force_N(double f_s, double mu, double v, double A, double b, double gap_low,
                       double gap_up, double h_min) {
  if (f_s <= 0.0) return 0.0;
  const double hl = std::max(gap_low, 0.0) + h_min, hu = std::max(gap_up, 0.0) + h_min;
  return -f_s * mu * v * A * b * b * (1.0 / (hl * hl * hl) + 1.0 / (hu * hu * hu));
}

double adhesion_force_N(double f_a, double A) {
  return f_a * kAtmosphere_Pa * A;
}

bool ring_collapses(const CollapseInput& c) {
  const bool eq17 = 0.5 * (c.p_above_Pa + c.p_below_Pa) > c.tension_pressure_Pa + c.p_behind_Pa;
  const bool eq18 =
      c.bottom_area_m2 * c.p_below_Pa + c.inertia_force_N > c.top_area_m2 * c.p_above_Pa;
  return eq17 && eq18;
}

double collapse_area_m2(const CollapseInput& c) {
  if (!ring_collapses(c)) return 0.0;
  const double p = 0.5 * (c.p_above_Pa + c.p_below_Pa) - c.tension_pressure_Pa - c.p_behind_Pa;
  const double q = p * c.ring_height_m;
  const double A = 3.0 * std::numbers::pi * q * std::pow(c.radius_m, 5) /
                   (c.youngs_modulus_Pa * c.I_in_plane_m4);
  return std::min(A, c.radius_m * c.end_gap_m);
}

}  // namespace ringtwist::ringgas
