// Piston kinematics (SPEC 4.1) against numerical derivatives; orifice flow (Eq. 6-7).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "ringgas/orifice_flow.hpp"
#include "ringgas/piston_kinematics.hpp"

namespace ringtwist::ringgas {
namespace {

const CrankGeometry kCrank{0.5 * 105.8e-3, 169.1e-3};

TEST(PistonKinematics, DerivativesMatchFiniteDifferencesOfThePosition) {
  const double h = 1e-4;
  for (double t = 0.0; t < 4 * std::numbers::pi; t += 0.37) {
    const double d1 =
        (piston_distance_m(kCrank, t + h) - piston_distance_m(kCrank, t - h)) / (2 * h);
    const double d2 = (piston_distance_m(kCrank, t + h) - 2 * piston_distance_m(kCrank, t) +
                       piston_distance_m(kCrank, t - h)) /
                      (h * h);
    EXPECT_NEAR(piston_distance_d1(kCrank, t), d1, 1e-9) << t;  // FD error ~ h^2 s''' ~ 1e-9 m
    EXPECT_NEAR(piston_distance_d2(kCrank, t), d2, 1e-7)
        << t;  // round-off of the 2nd difference ~ 2e-9
  }
}

TEST(PistonKinematics, DeadCentres) {
  const double r = kCrank.crank_radius_m, lam = r / kCrank.rod_length_m;
  EXPECT_DOUBLE_EQ(piston_distance_m(kCrank, 0.0), 0.0);
  EXPECT_NEAR(piston_distance_m(kCrank, std::numbers::pi), 2 * r, 1e-15);
  EXPECT_NEAR(piston_distance_d2(kCrank, 0.0), r * (1 + lam), 1e-15);                // up at TDC
  EXPECT_NEAR(piston_distance_d2(kCrank, std::numbers::pi), -r * (1 - lam), 1e-15);  // down at BDC
}

const GasProperties kGas{};

TEST(OrificeFlow, ChokedFlowAndCriticalRatio) {
  EXPECT_NEAR(critical_pressure_ratio(1.3), 0.5457, 1e-4);  // seed: 0.546
  EXPECT_NEAR(critical_pressure_ratio(1.4), 0.5283, 1e-4);  // seed: 0.528
  const double A = 1e-6, p = 5e6, T = 500, g = kGas.gamma, R = kGas.gas_constant_J_per_kgK;
  const double choked = kGas.discharge_coefficient * A * p * std::sqrt(g / (R * T)) *
                        std::pow(2 / (g + 1), (g + 1) / (2 * (g - 1)));
  EXPECT_NEAR(orifice_mass_flow(p, T, 1e5, 300, A, kGas), choked, 1e-12 * choked);
  EXPECT_NEAR(orifice_mass_flow(p, T, 0.5 * p, 300, A, kGas), choked,
              1e-12 * choked);  // below 0.546: choked
}

TEST(OrificeFlow, SignedByDirectionAndContinuous) {
  const double A = 2e-7;
  EXPECT_DOUBLE_EQ(orifice_mass_flow(3e5, 400, 1e5, 400, A, kGas),
                   -orifice_mass_flow(1e5, 400, 3e5, 400, A, kGas));
  // Continuity at the critical ratio and at the edge of the linear band.
  const double rc = critical_pressure_ratio(kGas.gamma), p = 2e5;
  for (double r : {rc, 1.0 - kLinearBand}) {
    const double below = orifice_mass_flow(p, 400, p * (r - 1e-9), 400, A, kGas);
    const double above = orifice_mass_flow(p, 400, p * (r + 1e-9), 400, A, kGas);
    EXPECT_NEAR(below, above, 1e-5 * below)
        << r;  // the slope over 2e-9 in r is ~1e-6 near the band
  }
  // Finite slope as dp -> 0: halving dp inside the band halves the flow.
  const double m1 = orifice_mass_flow(p, 400, p * (1 - 1e-5), 400, A, kGas);
  const double m2 = orifice_mass_flow(p, 400, p * (1 - 0.5e-5), 400, A, kGas);
  EXPECT_NEAR(m2 / m1, 0.5, 1e-9);
  EXPECT_EQ(orifice_mass_flow(p, 400, p, 400, A, kGas), 0.0);
}

TEST(OrificeFlow, SubsonicBranchIsEquationSix) {
  const double p1 = 2e5, p2 = 1.5e5, T = 450, A = 1e-6, g = kGas.gamma,
               R = kGas.gas_constant_J_per_kgK;
  const double r = p2 / p1;
  const double eq6 = kGas.discharge_coefficient * A * std::sqrt(2 * g / (R * (g - 1))) * p1 /
                     std::sqrt(T) * std::pow(r, 1 / g) * std::sqrt(1 - std::pow(r, (g - 1) / g));
  EXPECT_NEAR(orifice_mass_flow(p1, T, p2, 300, A, kGas), eq6, 1e-12 * eq6);
}

}  // namespace
}  // namespace ringtwist::ringgas
