#pragma once
// Isotropic linear-elastic material given by Young's modulus and Poisson's ratio; the shear
// modulus is derived, G = E / (2 (1 + nu)), never given independently.
namespace ringtwist::fea {

struct Material {
  double youngs_modulus_Pa = 0.0;  ///< E [Pa], > 0
  double poisson_ratio = 0.0;      ///< nu [-], -1 < nu < 0.5
  double density_kg_m3 = 0.0;      ///< rho [kg/m^3], >= 0 (only for masses)

  /// G = E / (2 (1 + nu)) [Pa].
  [[nodiscard]] double shear_modulus_Pa() const {
    return youngs_modulus_Pa / (2.0 * (1.0 + poisson_ratio));
  }
};

/// Throws ModelError naming `what` and the allowed range if E <= 0, nu outside (-1, 0.5),
/// or rho < 0, or any value is not finite.
void validate(const Material& m, const char* what = "material");

}  // namespace ringtwist::fea
