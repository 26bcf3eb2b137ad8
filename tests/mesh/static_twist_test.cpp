// SPEC 6.6: the static twist from the installation bending moment of an asymmetric section.
#include <gtest/gtest.h>

#include <cmath>

#include "mesh/polygon.hpp"
#include "mesh/ring_model.hpp"
#include "test_rings.hpp"

namespace ringtwist::mesh {
namespace {

// A ring with an inner step, its liner contact at the centroid height (so the ring tension
// has no lever arm) and a deep groove so that it twists and warps freely; returns the mean
// twist over the ring (weighted by arc) and the SPEC 6.6 value R (F_t R) I_rz / (E det).
struct StaticTwist {
  double fe = 0.0, formula = 0.0;
};

StaticTwist static_twist(InnerFeatureKind kind, Side side, double width, double depth,
                         bool bending = true) {
  RingCase c = test::top_ring();
  c.section.inner = {kind, side, width, depth};
  c.section.face.barrel_drop_m = 2e-6;
  test::put_liner_contact_at_centroid_height(c);
  c.groove.height_m = 2.2e-3;
  c.model.installation_bending = bending;
  RingModel m(c);
  EXPECT_TRUE(m.inserted().floating);
  StaticTwist t;
  for (std::size_t i = 0; i < m.theta().size(); ++i)
    t.fe += m.weights()[i] * m.inserted().sections[i].twist_rad;
  t.fe /= m.theta_end_rad();
  const PolygonMoments& pm = m.properties().moments;
  const double R = m.centroid_radius_m();
  t.formula = R * (c.tangential_force_N * R) * pm.I_rz_m4 /
              (c.material.youngs_modulus_Pa * (pm.I_rr_m4 * pm.I_zz_m4 - pm.I_rz_m4 * pm.I_rz_m4));
  return t;
}

TEST(StaticTwist, ZeroForASymmetricSection) {
  RingModel m(test::top_ring());
  for (const SectionPosition& s : m.inserted().sections) EXPECT_LT(std::abs(s.twist_rad), 1e-9);
}

TEST(StaticTwist, SignFollowsTheBevelSideAndMagnitudeTheFormula) {
  const StaticTwist top = static_twist(InnerFeatureKind::Step, Side::Top, 0.6e-3, 0.5e-3);
  const StaticTwist bottom = static_twist(InnerFeatureKind::Step, Side::Bottom, 0.6e-3, 0.5e-3);
  EXPECT_GT(top.fe, 0.0);
  EXPECT_LT(bottom.fe, 0.0);
  EXPECT_NEAR(top.fe, -bottom.fe, 1e-6 * top.fe);  // mirror images
  // The SPEC 6.6 formula is R times the curvature kappa_r = M_b I_rz / (E det) of an
  // unrestrained section, with M_b at its mean F_t R. A free split ring carries no out-of-plane
  // moment or torque, so (with psi = pi theta / theta_end)
  //   phi'' + phi = R kappa_bar (1 + cos psi)  ->  phi = R kappa_bar (1 + (psi/2) sin psi)
  //   + rigid tilt A cos psi, whose mean over the half ring is 0;
  // the mean twist of the free-floating ring is therefore 1.5 times the formula. The graded
  // mesh and the end gap keep the FE within 1 % of that.
  EXPECT_NEAR(top.fe, 1.5 * top.formula, 0.01 * 1.5 * top.formula);
}

TEST(StaticTwist, RatioOfTwoStepSizesMatchesTheFormula) {
  const StaticTwist a = static_twist(InnerFeatureKind::Step, Side::Top, 0.4e-3, 0.3e-3);
  const StaticTwist b = static_twist(InnerFeatureKind::Step, Side::Top, 0.7e-3, 0.45e-3);
  EXPECT_NEAR(a.fe / b.fe, a.formula / b.formula, 0.01 * a.formula / b.formula);
}

TEST(StaticTwist, SwitchedOffAsInTheSeed) {
  const StaticTwist t = static_twist(InnerFeatureKind::Step, Side::Top, 0.6e-3, 0.5e-3, false);
  EXPECT_LT(std::abs(t.fe), 1e-6 * std::abs(t.formula));
}

}  // namespace
}  // namespace ringtwist::mesh
