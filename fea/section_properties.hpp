#pragma once
// Cross-section properties of a beam, referred to the element's LOCAL axes:
// local x runs along the beam (node I -> node J); local y and z are the section's principal
// axes (the K-plane of the seed, Fig. 73, is the local x-y plane).
namespace ringtwist::fea {

struct SectionProperties {
  double area_m2 = 0.0;          ///< A [m^2]
  double Iy_m4 = 0.0;            ///< second moment about local y, integral of z^2 dA [m^4]
  double Iz_m4 = 0.0;            ///< second moment about local z, integral of y^2 dA [m^4]
  double J_m4 = 0.0;             ///< Saint-Venant torsion constant [m^4]
  double shear_area_y_m2 = 0.0;  ///< effective shear area for shear force along local y [m^2]
  double shear_area_z_m2 = 0.0;  ///< effective shear area for shear force along local z [m^2]
};

/// Throws ModelError naming `what` unless every property is finite and > 0.
void validate(const SectionProperties& s, const char* what = "section");

}  // namespace ringtwist::fea
