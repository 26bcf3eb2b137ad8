#pragma once
// Axial forces on a ring besides gas pressure, and ring collapse (seed Eq. 11-22, SPEC 4.4).
namespace ringtwist::ringgas {

/// Liner friction (Eq. 12-13): F = p (pi D h) f with the empirical f = 4.8 sqrt(mu V / p) of
/// the seed, in US units there (mu [reyn], V [in/s], p [psi]); converted, f = 4.8
/// sqrt(mu V / (0.0254 m * p)) with mu [Pa s], V [m/s], p [Pa], so
///   |F| = pi D h 4.8 sqrt(mu |V| p / 0.0254).
/// `p_net_Pa` is the radial pressure pressing the face on the liner (ring tension plus the gas
/// behind the ring minus the mean of the lands), clamped at 0. The force opposes the ring's
/// sliding velocity along the liner, `v_up` (up positive); a tanh over kFrictionVelocity_m_s
/// smooths the reversal at the dead centres.
double liner_friction_N(double bore_m, double ring_height_m, double viscosity_Pa_s, double p_net_Pa,
                        double v_up_m_s);
inline constexpr double kFrictionVelocity_m_s = 0.01;

/// Squeeze-film damping (Eq. 14): S = -f_s mu v A b^2 (1/h_low^3 + 1/h_up^3), the films
/// below and above the ring resisting its velocity v relative to the groove; h = gap + h_min.
double squeeze_force_N(double f_s, double viscosity_Pa_s, double v_m_s, double wetted_area_m2,
                       double radial_width_m, double gap_low_m, double gap_up_m, double min_film_m);

/// Adhesion (Eq. 15): Q = f_a p_atm A, the force needed to pull a seated ring off a flank.
double adhesion_force_N(double f_a, double wetted_area_m2);
inline constexpr double kAtmosphere_Pa = 101325.0;

struct CollapseInput {
  double p_above_Pa = 0, p_behind_Pa = 0, p_below_Pa = 0;  ///< p1, p2, p3
  double tension_pressure_Pa = 0;                          ///< p_RT = 2 F_t / (D h)
  double top_area_m2 = 0, bottom_area_m2 = 0;              ///< A1, A3
  double inertia_force_N = 0;                              ///< m x'' (up positive)
  double radius_m = 0, youngs_modulus_Pa = 0, I_in_plane_m4 = 0, ring_height_m = 0, end_gap_m = 0;
};

/// True when both collapse conditions hold: (p1 + p3)/2 > p_RT + p2 (Eq. 17) and
/// A3 p3 + m x'' > A1 p1 (Eq. 18).
bool ring_collapses(const CollapseInput& c);

/// Extra flow area past the face while collapsed (Eq. 21 with Eq. 22's cap):
/// A = 3 pi q R^5 / (E I), q = ((p1 + p3)/2 - p_RT - p2) h the net inward line load, capped at
/// R d_ec; 0 when the ring does not collapse.
double collapse_area_m2(const CollapseInput& c);

}  // namespace ringtwist::ringgas
