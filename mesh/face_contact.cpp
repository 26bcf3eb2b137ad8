#include "mesh/face_contact.hpp"

#include <algorithm>
#include <cmath>

namespace ringtwist::mesh {

FaceContactProfile face_contact_profile(const SectionShape& s, const CrossSection& c) {
  FaceContactProfile f;
  f.apex = c.liner_contact;
  f.z_min_m = f.z_max_m = c.liner_contact.y();
  if (!s.polygon.vertices.empty() || s.face.shape != FaceShape::Barrel) return f;
  const double h = s.height_m, drop = s.face.barrel_drop_m;
  f.radius_m = (0.25 * h * h + drop * drop) / (2.0 * drop);  // as make_cross_section's arc
  f.z_min_m = 0.0;
  f.z_max_m = h;
  return f;
}

Point2 face_contact_point(const FaceContactProfile& f, double phi) {
  if (f.radius_m <= 0.0) return f.apex;
  const double rho = f.radius_m;
  // Clamp the normal's angle to the arc's ends: beyond them the contact stays at the edge.
  const double s_lo = (f.apex.y() - f.z_max_m) / rho, s_hi = (f.apex.y() - f.z_min_m) / rho;
  const double s = std::clamp(std::sin(phi), s_lo, s_hi);
  return {f.apex.x() - rho * (1.0 - std::sqrt(1.0 - s * s)), f.apex.y() - rho * s};
}

bool face_contact_rolls(const FaceContactProfile& f, double phi) {
  if (f.radius_m <= 0.0) return false;
  const double z = f.apex.y() - f.radius_m * std::sin(phi);
  return z > f.z_min_m && z < f.z_max_m;
}

}  // namespace ringtwist::mesh
