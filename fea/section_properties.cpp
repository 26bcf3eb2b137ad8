#include "fea/section_properties.hpp"

#include <cmath>
#include <string>

#include "fea/error.hpp"

namespace ringtwist::fea {

namespace {
void require_positive(double v, const std::string& what, const char* field) {
  if (!std::isfinite(v) || v <= 0.0)
    throw ModelError(what + ": " + field + " must be finite and > 0, got " + std::to_string(v));
}
}  // namespace

void validate(const SectionProperties& s, const char* what) {
  const std::string w(what);
  require_positive(s.area_m2, w, "area_m2");
  require_positive(s.Iy_m4, w, "Iy_m4");
  require_positive(s.Iz_m4, w, "Iz_m4");
  require_positive(s.J_m4, w, "J_m4");
  require_positive(s.shear_area_y_m2, w, "shear_area_y_m2");
  require_positive(s.shear_area_z_m2, w, "shear_area_z_m2");
}

}  // namespace ringtwist::fea
