#include "ringgas/orifice_flow.hpp"

#include <cmath>

namespace ringtwist::ringgas {

double critical_pressure_ratio(double gamma) {
  // Called for every flow evaluation with the same gamma: remember the last one.
  thread_local double last_gamma = 0.0, last_ratio = 0.0;
  if (gamma != last_gamma) {
    last_ratio = std::pow(2.0 / (gamma + 1.0), gamma / (gamma - 1.0));
    last_gamma = gamma;
  }
  return last_ratio;
}

namespace {
// Unsigned flow from upstream (p1, T1) to a downstream ratio r = p2/p1 <= 1 (no band).
double flow_at_ratio(double p1, double T1, double r, double A, const GasProperties& g) {
  const double gm = g.gamma;
  const double rc = critical_pressure_ratio(gm);
  if (r < rc) r = rc;
  const double c =
      g.discharge_coefficient * A * std::sqrt(2.0 * gm / (g.gas_constant_J_per_kgK * (gm - 1.0)));
  const double lr = std::log(r);  // r^a = exp(a ln r): one log for both powers
  const double term = 1.0 - std::exp((gm - 1.0) / gm * lr);
  return c * p1 / std::sqrt(T1) * std::exp(lr / gm) * std::sqrt(term > 0.0 ? term : 0.0);
}
}  // namespace

double orifice_mass_flow(double p_a, double T_a, double p_b, double T_b, double A,
                         const GasProperties& g) {
  if (A <= 0.0 || p_a == p_b) return 0.0;
  const bool forward = p_a > p_b;
  const double p1 = forward ? p_a : p_b, p2 = forward ? p_b : p_a, T1 = forward ? T_a : T_b;
  const double r = p2 / p1;
  double m;
  if (r > 1.0 - kLinearBand) {
    const double edge = flow_at_ratio(p1, T1, 1.0 - kLinearBand, A, g);
    m = edge * (1.0 - r) / kLinearBand;
  } else {
    m = flow_at_ratio(p1, T1, r, A, g);
  }
  return forward ? m : -m;
}

}  // namespace ringtwist::ringgas
