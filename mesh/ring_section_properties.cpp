#include "mesh/ring_section_properties.hpp"

namespace ringtwist::mesh {

double cowper_shear_coefficient(double nu) {
  return 10.0 * (1.0 + nu) / (12.0 + 11.0 * nu);
}

RingSectionProperties compute_section_properties(const CrossSection& s, double nu, double rho) {
  RingSectionProperties p;
  p.moments = polygon_moments(s.polygon);
  p.principal = fea::principal_axes(p.moments.I_rr_m4, p.moments.I_zz_m4, p.moments.I_rz_m4);
  const TorsionResult t = torsion_constant(s.polygon);
  p.J_m4 = t.J_m4;
  p.J_estimated_rel_error = t.estimated_rel_error;
  p.shear_coefficient = cowper_shear_coefficient(nu);
  p.shear_area_m2 = p.shear_coefficient * p.moments.area_m2;
  p.mass_per_length_kg_per_m = rho * p.moments.area_m2;
  return p;
}

}  // namespace ringtwist::mesh
