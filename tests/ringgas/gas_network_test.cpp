// The gas network integrated by CVODE against exact solutions: a volume discharging through a
// choked orifice, two closed volumes equalising.
#include "ringgas/gas_network.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "ringgas/ode_integrator.hpp"

namespace ringtwist::ringgas {
namespace {

// A network with fixed path areas and fixed boundary pressures as an ODE.
class FixedNetwork : public OdeSystem {
 public:
  FixedNetwork(GasNetwork n, std::vector<double> bp, std::vector<double> areas)
      : net(std::move(n)), boundary(std::move(bp)), area(std::move(areas)) {}
  int size() const override { return net.state_size(); }
  bool rhs(double, const double* y, double* dydt) override {
    net.rates(y, boundary, area, dydt, flow);
    return true;
  }
  std::vector<int> quadrature_components() const override {
    std::vector<int> q;
    for (int k = net.state_size() - 2 * net.path_count(); k < net.state_size(); ++k) q.push_back(k);
    return q;
  }
  GasNetwork net;
  std::vector<double> boundary, area, flow;
};

OdeOptions options(const GasNetwork& n, double rel) {
  OdeOptions o;
  o.relative_tolerance = rel;
  o.absolute_tolerance = n.state_scale();
  for (double& a : o.absolute_tolerance) a *= rel * 1e-3;
  return o;
}

// tau = V / (K_c A a0) ((gamma + 1)/2)^((gamma + 1)/(2 (gamma - 1))), a0 = sqrt(gamma R T0).
double discharge_time_constant(const GasProperties& g, double V, double A, double T0) {
  const double a0 = std::sqrt(g.gamma * g.gas_constant_J_per_kgK * T0);
  return V / (g.discharge_coefficient * A * a0) *
         std::pow(0.5 * (g.gamma + 1), (g.gamma + 1) / (2 * (g.gamma - 1)));
}

struct Discharge {
  double t, p_over_p0;
};

std::vector<Discharge> discharge(bool adiabatic, double rel) {
  const GasProperties gas{};
  GasNetwork n(gas);
  const double V = 1e-6, T0 = 500, p0 = 20e5, A = 1e-7;
  const int vol = n.add_volume("tank", V, T0, adiabatic);
  const int out = n.add_boundary("vacuum", 300);
  n.add_path("orifice", vol, out);
  std::vector<double> y(static_cast<std::size_t>(n.state_size()), 0.0);
  n.set_volume_pressure(y.data(), vol, p0);
  // Downstream at 1 Pa: the flow stays choked over the whole test.
  FixedNetwork sys(n, {0.0, 1.0}, {A});
  OdeIntegrator ode(sys, options(n, rel), 0.0, y);
  const double tau = discharge_time_constant(gas, V, A, T0);
  std::vector<Discharge> out_pts;
  std::vector<double> bp = {0.0, 1.0}, p, T;
  for (int k = 1; k <= 10; ++k) {
    const double t = 0.2 * k * tau;
    const std::vector<double>& s = ode.advance_to(t);
    n.node_states(s.data(), bp, p, T);
    out_pts.push_back({t / tau, p[vol] / p0});
  }
  return out_pts;
}

TEST(GasNetwork, AdiabaticChokedDischargeMatchesTheExactSolution) {
  // p/p0 = (1 + (gamma - 1)/2 t/tau)^(-2 gamma/(gamma - 1)).
  const double g = GasProperties{}.gamma;
  for (const Discharge& d : discharge(true, 1e-8)) {
    const double exact = std::pow(1 + 0.5 * (g - 1) * d.t, -2 * g / (g - 1));
    EXPECT_NEAR(d.p_over_p0, exact, 1e-6 * exact) << "t/tau = " << d.t;
  }
}

TEST(GasNetwork, IsothermalChokedDischargeIsExponential) {
  // With the volume's temperature held (Eq. 8): p/p0 = exp(-t/tau), same tau.
  for (const Discharge& d : discharge(false, 1e-8))
    EXPECT_NEAR(d.p_over_p0, std::exp(-d.t), 1e-6 * std::exp(-d.t));
}

TEST(GasNetwork, DischargeConvergesWithTheTolerance) {
  const double g = GasProperties{}.gamma;
  auto error = [&](double rel) {
    double e = 0;
    for (const Discharge& d : discharge(true, rel))
      e = std::max(e, std::abs(d.p_over_p0 - std::pow(1 + 0.5 * (g - 1) * d.t, -2 * g / (g - 1))));
    return e;
  };
  const double e4 = error(1e-4), e6 = error(1e-6), e8 = error(1e-8);
  EXPECT_LT(e6, e4);
  EXPECT_LT(e8, e6);
  EXPECT_LT(e8, 1e-6);
}

TEST(GasNetwork, TwoClosedVolumesEqualiseAndConserveMass) {
  const GasProperties gas{};
  GasNetwork n(gas);
  const double T = 400, V1 = 2e-7, V2 = 7e-7, p1 = 8e5, p2 = 1e5;
  const int a = n.add_volume("a", V1, T), b = n.add_volume("b", V2, T);
  n.add_path("a-b", a, b);
  std::vector<double> y(static_cast<std::size_t>(n.state_size()), 0.0);
  n.set_volume_pressure(y.data(), a, p1);
  n.set_volume_pressure(y.data(), b, p2);
  const double m0 = n.volume_mass(y.data());
  FixedNetwork sys(n, {0.0, 0.0}, {1e-7});
  OdeIntegrator ode(sys, options(n, 1e-8), 0.0, y);
  const std::vector<double>& s = ode.advance_to(0.05);
  std::vector<double> p, Tn;
  n.node_states(s.data(), {0.0, 0.0}, p, Tn);
  // Same temperature: the common pressure is R T (m1 + m2) / (V1 + V2).
  const double p_final = gas.gas_constant_J_per_kgK * T * m0 / (V1 + V2);
  EXPECT_NEAR(p[a], p_final, 1e-6 * p_final);
  EXPECT_NEAR(p[b], p_final, 1e-6 * p_final);
  EXPECT_NEAR(n.volume_mass(s.data()), m0, 1e-13 * m0);  // round-off
  // What crossed the path is what left a.
  EXPECT_NEAR(n.forward_mass(s.data(), 0) - n.backward_mass(s.data(), 0), y[0] - s[0], 1e-13 * m0);
}

}  // namespace
}  // namespace ringtwist::ringgas
