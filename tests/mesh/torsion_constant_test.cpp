// Saint-Venant torsion constant by the P1 Prandtl solver (mesh/torsion_constant.hpp).
#include "mesh/torsion_constant.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace ringtwist::mesh {
namespace {

// Rectangle series (Timoshenko & Goodier), converged to round-off: independent of the FE.
double rectangle_series(double a, double t) {
  const double w = std::max(a, t), s = std::min(a, t);
  double sum = 0;
  for (int n = 1; n < 400; n += 2)
    sum += std::tanh(n * std::numbers::pi * w / (2 * s)) / std::pow(n, 5);
  return s * s * s * w / 3 * (1 - 192 / std::pow(std::numbers::pi, 5) * (s / w) * sum);
}

TEST(TorsionConstant, RectanglesMatchTheSeries) {
  for (double aspect : {1.0, 2.47, 6.0}) {
    const double t = 1.5e-3, w = aspect * t;
    const std::vector<Point2> poly = {{0, 0}, {w, 0}, {w, t}, {0, t}};
    const TorsionResult r = torsion_constant(poly);
    const double exact = rectangle_series(w, t);
    // The default mesh is accurate to about 1e-5 after extrapolation; allow 5e-5.
    EXPECT_NEAR(r.J_m4, exact, 5e-5 * exact) << "aspect " << aspect;
    // The error indicator is an honest bound on the fine-mesh error.
    EXPECT_GT(std::abs(r.J_fine_m4 - exact) / exact, 0.3 * r.estimated_rel_error);
  }
}

TEST(TorsionConstant, ConvergesUnderRefinementForABevelledSection) {
  const std::vector<Point2> poly = {
      {0.5e-3, 0}, {3.7e-3, 0}, {3.7e-3, 1.5e-3}, {0, 1.5e-3}, {0, 0.4e-3}};
  const double coarse = torsion_constant(poly, 2000).J_m4;
  const double fine = torsion_constant(poly, 20000).J_m4;
  const double finest = torsion_constant(poly, 80000).J_m4;
  EXPECT_LT(std::abs(fine - finest), std::abs(coarse - finest));
  EXPECT_LT(std::abs(fine - finest) / finest, 1e-4);
  // Removing material lowers J below the full rectangle's.
  EXPECT_LT(finest, rectangle_series(3.7e-3, 1.5e-3));
}

TEST(TorsionConstant, EquilateralTriangleClosedForm) {
  // J = sqrt(3)/80 a^4 for an equilateral triangle of side a.
  const double a = 2e-3;
  const std::vector<Point2> poly = {{0, 0}, {a, 0}, {a / 2, a * std::sqrt(3.0) / 2}};
  const double exact = std::sqrt(3.0) / 80 * std::pow(a, 4);
  EXPECT_NEAR(torsion_constant(poly).J_m4, exact, 5e-5 * exact);
}

}  // namespace
}  // namespace ringtwist::mesh
