// Conformability of the ring to a distorted bore against the closed-form curved-beam criterion
// (docs/model.md, "Bore distortion"): a closed, thin, inextensible ring pressed outward by a
// uniform line load q0 = F_t / R needs the radial line load q_k = E I (k^2 - 1)^2 u_k / R^4
// to follow a bore harmonic u_k cos(k theta); it stays in contact while q_k <= q0:
//   u_lim(k) = F_t R^3 / (E I (k^2 - 1)^2).
// Also: a distortion the open ring follows leaves no gap.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "mesh/light_gap.hpp"
#include "mesh/ring_model.hpp"
#include "tests/mesh/test_rings.hpp"

using namespace ringtwist;

namespace {

// A flat rectangular closed ring with the tension as a uniform outward line load at the
// centroids (the closed form's load), liner contact at mid-height = the centroid's height (no
// twist coupling).
mesh::RingCase closed_ring(int order, double amplitude_m) {
  mesh::RingCase c = test::top_ring();
  c.section.face = mesh::FaceProfile{};  // flat
  c.end_gap_m = 0.0;
  c.model.closed_ring = true;
  c.model.installation_bending = false;
  c.model.gap_grading = 1.0;
  c.bore_distortion.harmonics = {{order, amplitude_m, 0.0}};
  return c;
}

double closed_form_limit_m(const mesh::RingModel& m, int k) {
  const mesh::RingCase& c = m.ring_case();
  const double R = m.centroid_radius_m();
  const double b = c.section.radial_width_m, h = c.section.height_m;
  const double I = h * b * b * b / 12.0;  // in-plane bending (about e_z)
  const double f = k * k - 1.0;
  return c.tangential_force_N * R * R * R / (c.material.youngs_modulus_Pa * I * f * f);
}

// Shear flexibility of mode k relative to bending, E I (k / R)^2 / (kappa G A) with Cowper's
// rectangle factor: the Timoshenko FE ring follows a harmonic with that much less load.
double shear_fraction(const mesh::RingModel& m, int k) {
  const mesh::RingCase& c = m.ring_case();
  const double nu = c.material.poisson_ratio, b = c.section.radial_width_m;
  const double kappa = 10.0 * (1.0 + nu) / (12.0 + 11.0 * nu);
  const double E_over_G = 2.0 * (1.0 + nu);
  const double R = m.centroid_radius_m();
  return E_over_G / kappa * (b * b / 12.0) * (k * k) / (R * R);
}

// Amplitude at which the first liner contact opens: while all are closed every section's liner
// force is linear in the amplitude; two solves give each line's zero.
double fe_limit_m(int k, double guess_m) {
  double limit = INFINITY;
  mesh::RingModel a(closed_ring(k, 0.3 * guess_m)), b(closed_ring(k, 0.6 * guess_m));
  const mesh::RingPosition pa = a.solve(0.0, 0.0), pb = b.solve(0.0, 0.0);
  for (std::size_t i = 0; i < pa.sections.size(); ++i) {
    EXPECT_TRUE(pa.sections[i].liner_contact && pb.sections[i].liner_contact);
    const double fa = pa.sections[i].liner_force_N, fb = pb.sections[i].liner_force_N;
    if (fb < fa) limit = std::min(limit, 0.3 * guess_m + (0.6 - 0.3) * guess_m * fa / (fa - fb));
  }
  return limit;
}

}  // namespace

// The FE limit against the closed form, orders 2 to 4. The closed form is an Euler-Bernoulli
// ring; the FE beam is Timoshenko, whose shear flexibility lets it follow mode k with less
// load: its limit is the closed form times (1 + shear_fraction) (0.74 % for k = 2, 2.9 % for
// k = 4 on this 3.7 mm ring in a 90 mm bore). Allowed beyond that: 0.1 % (hoop extension,
// b^2 / 12 R^2 = 6e-4 of the load; 181 sections over the half ring, (k dtheta)^2 / 12 < 2e-5;
// the penalty, 1e-6). Measured: within 0.015 % for all three.
TEST(Conformability, ClosedRingLosesContactAtTheCurvedBeamLimit) {
  for (int k : {2, 3, 4}) {
    mesh::RingModel probe(closed_ring(k, 1e-6));
    const double closed = closed_form_limit_m(probe, k);
    const double fe = fe_limit_m(k, closed);
    const double shear = shear_fraction(probe, k);
    std::printf("order %d: closed form %.5g um, FE %.5g um (%+.3f %%), shear estimate %.3f %%\n", k,
                closed * 1e6, fe * 1e6, 100.0 * (fe / closed - 1.0), 100.0 * shear);
    EXPECT_NEAR(fe / closed, 1.0 + shear, 1e-3) << "order " << k;
  }
}

// Around the limit the face leaves the bore: 1 % below it the face touches everywhere (no
// light gap, no face path); 5 % above it the contact opens where the bore recedes most
// (theta = 0, 2 pi / k, ...) by nanometres (the ring leaves over a wide arc, 63 deg, so the
// gap grows slowly), below kLightGapResolution_m: no face path yet. At 3 times the limit the
// gap exceeds it and the face path is the gap beyond the resolution times the bore's arc.
TEST(Conformability, GapOpensAboveTheLimitOnly) {
  const int k = 3;
  mesh::RingModel probe(closed_ring(k, 1e-6));
  const double limit = fe_limit_m(k, closed_form_limit_m(probe, k));
  {
    mesh::RingModel m(closed_ring(k, 0.99 * limit));
    const mesh::RingPosition p = m.solve(0.0, 0.0);
    const mesh::LightGapSummary g = mesh::summarise_light_gap(m, p);
    EXPECT_EQ(g.open_arc_rad, 0.0);
    EXPECT_EQ(g.max_light_gap_m, 0.0);
    EXPECT_EQ(p.area_face_m2, 0.0);
  }
  for (double factor : {1.05, 1.5, 2.0, 3.0, 5.0}) {
    mesh::RingModel m(closed_ring(k, factor * limit));
    const mesh::RingPosition p = m.solve(0.0, 0.0);
    const mesh::LightGapSummary g = mesh::summarise_light_gap(m, p);
    std::printf("%.2f x the limit: largest light gap %.4g um, open over %.3g deg, "
                "nonconforming over %.3g deg, face path %.3g mm^2\n",
                factor, g.max_light_gap_m * 1e6, g.open_arc_rad * 180 / std::numbers::pi,
                g.nonconforming_arc_rad * 180 / std::numbers::pi, p.area_face_m2 * 1e6);
    EXPECT_GT(g.open_arc_rad, 0.0);
    EXPECT_GT(g.max_light_gap_m, 0.0);
    EXPECT_NEAR(std::fmod(g.theta_of_max_rad + 1e-9, 2 * std::numbers::pi / k), 0.0, 1e-6);
    double face = 0.0;
    for (std::size_t i = 0; i < p.sections.size(); ++i)
      face += 2.0 * m.weights()[i] * 0.5 * m.ring_case().bore_diameter_m *
              std::max(p.sections[i].light_gap_m - mesh::kLightGapResolution_m, 0.0);
    EXPECT_NEAR(p.area_face_m2, face, 1e-12 * face);
    if (factor == 1.05) {
      EXPECT_LT(g.max_light_gap_m, mesh::kLightGapResolution_m);
      EXPECT_EQ(p.area_face_m2, 0.0);
    }
    if (factor == 3.0) {
      EXPECT_GT(p.area_face_m2, 0.0);
      ASSERT_FALSE(g.nonconforming_stretches_rad.empty());
      EXPECT_EQ(g.nonconforming_stretches_rad.front().first, 0.0);  // where the bore recedes
    }
  }
}

// The shipped-size open top ring (installation bending, end gap) in an oval bore of 5 um (its
// closed-ring limit for order 2 is ~115 um): it conforms, no light gap above
// kLightGapResolution_m anywhere, no face path; the sections follow the bore to 20 nm (4e-3 of
// the 5 um) plus any gap: the penalty sinks 3e-10 m under the tension, 8 nm under the
// concentrated reaction the very tip carries when the bore recedes there. The free ends cannot
// bend to the bore's changed curvature (no moment at a free end) and lift off over the last
// degrees by nanometres (measured: 11 nm with the bore wider across the gap, phase 0; 76 nm
// narrower, phase 180, where the tips curl in over 12 deg), below kLightGapResolution_m: the
// tip effect.
TEST(Conformability, OpenRingFollowsASmallOvality) {
  for (double phase : {0.0, std::numbers::pi}) {
    mesh::RingCase c = test::top_ring();
    c.bore_distortion.harmonics = {{2, 5e-6, phase}};
    mesh::RingModel m(c);
    EXPECT_FALSE(m.whole_ring());
    for (const mesh::RingPosition& p :
         {m.inserted(), m.solve(0.0, 0.0), m.seat(), m.solve(-20, 0.05)}) {
      EXPECT_EQ(p.area_face_m2, 0.0);
      const mesh::LightGapSummary g = mesh::summarise_light_gap(m, p);
      EXPECT_EQ(g.nonconforming_arc_rad, 0.0);
      if (g.open_arc_rad > 0.0) {
        EXPECT_GT(g.theta_of_max_rad, 0.9 * m.theta_end_rad());
      }
      for (const mesh::SectionPosition& s : p.sections) {
        EXPECT_NEAR(s.bore_deviation_m, 5e-6 * std::cos(2 * s.theta_rad - phase), 1e-18);
        EXPECT_NEAR(s.centroid_dr_m, s.bore_deviation_m, 2e-8 + s.light_gap_m) << s.theta_rad;
      }
    }
    const mesh::LightGapSummary g = mesh::summarise_light_gap(m, m.solve(0.0, 0.0));
    std::printf("phase %.0f deg: tips lift by %.3g nm at %.2f deg, open over %.3g deg\n",
                phase * 180 / std::numbers::pi, g.max_light_gap_m * 1e9,
                g.theta_of_max_rad * 180 / std::numbers::pi,
                g.open_arc_rad * 180 / std::numbers::pi);
  }
}

// A round bore's face seals (the seed's model; leaving a round bore under gas load is the
// cycle's collapse): at the second ring's most wedged shipped-grid load its tips lift (a light
// gap is reported) but there is no face path.
TEST(Conformability, RoundBoreHasNoFacePath) {
  mesh::RingModel m(test::second_ring());
  const mesh::RingPosition p = m.solve(-550.0, -1.1);
  const mesh::LightGapSummary g = mesh::summarise_light_gap(m, p);
  std::printf("round bore, F = -550 N, M = -1.1 N m: largest light gap %.3g um at %.1f deg\n",
              g.max_light_gap_m * 1e6, g.theta_of_max_rad * 180 / std::numbers::pi);
  EXPECT_GT(g.max_light_gap_m, 0.0);
  EXPECT_EQ(p.area_face_m2, 0.0);
}
