#include "fea/material.hpp"

#include <cmath>
#include <string>

#include "fea/error.hpp"

namespace ringtwist::fea {

void validate(const Material& m, const char* what) {
  const std::string w(what);
  if (!std::isfinite(m.youngs_modulus_Pa) || m.youngs_modulus_Pa <= 0.0)
    throw ModelError(w + ": Young's modulus must be > 0 Pa, got " +
                     std::to_string(m.youngs_modulus_Pa));
  if (!std::isfinite(m.poisson_ratio) || m.poisson_ratio <= -1.0 || m.poisson_ratio >= 0.5)
    throw ModelError(w + ": Poisson's ratio must be in (-1, 0.5), got " +
                     std::to_string(m.poisson_ratio));
  if (!std::isfinite(m.density_kg_m3) || m.density_kg_m3 < 0.0)
    throw ModelError(w + ": density must be >= 0 kg/m^3, got " + std::to_string(m.density_kg_m3));
}

}  // namespace ringtwist::fea
