#pragma once
// Quasi-steady compressible flow through an orifice (seed Eq. 6, 7; SPEC 4.3).
//
//   mdot = K_c A sqrt(2 gamma / (R (gamma - 1))) p1 / sqrt(T1) (p2/p1)^(1/gamma)
//          sqrt(1 - (p2/p1)^((gamma-1)/gamma))                      for p2/p1 > r_crit,
//   r_crit = (2 / (gamma + 1))^(gamma / (gamma - 1))                 (Eq. 7),
// and the choked value (p2/p1 = r_crit) below it. Flow runs from the higher to the lower
// pressure; the sign says which way.
//
// Near p2/p1 = 1 the square root has an infinite slope, which makes an implicit integrator's
// Newton iteration fail. For p2/p1 > 1 - kLinearBand the flow is continued linearly in the
// pressure difference from its value at the band edge (continuous, finite slope); the band is
// 0.1 % of the upstream pressure, where the flow is a few per cent of its choked value.
namespace ringtwist::ringgas {

struct GasProperties {
  double gamma = 1.3;  ///< ratio of specific heats (combustion gas)
  double gas_constant_J_per_kgK = 287.0;
  double discharge_coefficient = 0.65;  ///< K_c
};

inline constexpr double kLinearBand = 1e-3;

/// Critical pressure ratio (Eq. 7).
double critical_pressure_ratio(double gamma);

/// Signed mass flow [kg/s] from side a to side b through area A [m^2]; each side's pressure
/// [Pa] and temperature [K] (the upstream side's temperature is used).
double orifice_mass_flow(double p_a, double T_a, double p_b, double T_b, double area_m2,
                         const GasProperties& g);

}  // namespace ringtwist::ringgas
