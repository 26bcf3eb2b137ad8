#pragma once
// Properties of a ring cross-section (SPEC 3.2): area, centroid, second moments about the
// centroid in (r, z), principal axes, Saint-Venant torsion constant, shear area, mass per
// length.
#include "fea/principal_axes.hpp"
#include "mesh/cross_section.hpp"
#include "mesh/polygon.hpp"
#include "mesh/torsion_constant.hpp"

namespace ringtwist::mesh {

struct RingSectionProperties {
  PolygonMoments moments;          ///< A, centroid, I_rr, I_zz, I_rz (exact for the polygon)
  fea::PrincipalAxes2D principal;  ///< axis 1 nearest e_r, angle alpha toward e_z
  double J_m4 = 0.0;               ///< Prandtl stress function, P1 FE + Richardson
  double J_estimated_rel_error = 0.0;
  double shear_coefficient = 0.0;  ///< k of A_s = k A (both directions)
  double shear_area_m2 = 0.0;
  double mass_per_length_kg_per_m = 0.0;  ///< rho A, per unit length of the centroid line
};

/// Cowper's shear coefficient of a solid rectangle, k = 10 (1 + nu) / (12 + 11 nu), used for
/// every ring section (they are near-rectangular): shear flexibility enters the ring's answers
/// at relative order beta ~ 1e-3, so the approximation of k for bevels/steps is below 1e-4.
double cowper_shear_coefficient(double poisson_ratio);

RingSectionProperties compute_section_properties(const CrossSection& s, double poisson_ratio,
                                                 double density_kg_m3);

}  // namespace ringtwist::mesh
