// Compression-only springs and the active-set iteration (SPEC 3.5).
#include <gtest/gtest.h>

#include "fea/assembly.hpp"
#include "fea/error.hpp"
#include "fea/chain_contact_solver.hpp"
#include "fea/static_solver.hpp"
#include "test_frames.hpp"

namespace ringtwist::fea {
namespace {

using Eigen::Vector3d;
using test::steel;
using test::test_section;

constexpr double kL = 0.6;  // beam length [m]

// Simply supported two-element beam (pinned at 0 with torsion held, roller at 2) with a
// downward central load P and a compression-only spring of stiffness k under the centre,
// with an initial gap g. Two Timoshenko elements are exact for this nodal load.
Model gap_beam(double P, double k, double g) {
  Model m;
  for (int i = 0; i < 3; ++i) m.add_node({kL * i / 2, 0, 0});
  m.add_beam(0, 1, test_section(), steel(), {0, 1, 0});
  m.add_beam(1, 2, test_section(), steel(), {0, 1, 0});
  for (Dof d : {Dof::Ux, Dof::Uy, Dof::Uz, Dof::Rx}) m.restrain(0, d);
  for (Dof d : {Dof::Uy, Dof::Uz}) m.restrain(2, d);
  m.add_load(1, {0, -P, 0});
  Spring s;
  s.node = 1;
  s.direction = {0, -1, 0};  // the obstacle is below
  s.stiffness_N_per_m = k;
  s.gap_m = g;
  s.kind = SpringKind::CompressionOnly;
  m.add_spring(s);
  return m;
}

double midspan_stiffness() {
  const SectionProperties s = test_section();
  const double E = steel().youngs_modulus_Pa, G = steel().shear_modulus_Pa();
  return 1.0 / (kL * kL * kL / (48 * E * s.Iz_m4) + kL / (4 * G * s.shear_area_y_m2));
}

TEST(Contact, SpringStaysOpenWhileTheGapIsNotClosed) {
  const double P = 500, kb = midspan_stiffness();
  const double free_deflection = P / kb;
  const Solution s = StaticSolver(gap_beam(P, 1e8, 1.5 * free_deflection)).solve();
  EXPECT_EQ(s.contact.active_count, 0);
  EXPECT_NEAR(-s.translation(1).y(), free_deflection, 1e-10 * free_deflection);
  EXPECT_EQ(s.spring_force_N[0], 0.0);
}

TEST(Contact, ClosedGapCarriesTheClosedFormForce) {
  const double P = 500, kb = midspan_stiffness(), k = 3 * kb;
  const double g = 0.4 * P / kb;
  const Solution s = StaticSolver(gap_beam(P, k, g)).solve();
  ASSERT_EQ(s.contact.active_count, 1);
  const double delta = (P + k * g) / (kb + k);  // kb delta + k (delta - g) = P
  EXPECT_NEAR(-s.translation(1).y(), delta, 1e-10 * delta);
  EXPECT_NEAR(s.spring_force_N[0], k * (delta - g), 1e-8 * P);
  EXPECT_NEAR(s.contact.max_penetration_m, delta - g, 1e-10 * delta);
}

// A free beam on a bed of compression-only springs with an end moment: part of it lifts off.
Model beam_on_bed(int springs, double moment, double down_force) {
  Model m;
  for (int i = 0; i < springs; ++i) m.add_node({kL * i / (springs - 1), 0, 0});
  for (int i = 0; i + 1 < springs; ++i) m.add_beam(i, i + 1, test_section(), steel(), {0, 1, 0});
  for (int i = 0; i < springs; ++i) {
    Spring s;
    s.node = i;
    s.direction = {0, -1, 0};
    s.stiffness_N_per_m = 2e6;
    s.kind = SpringKind::CompressionOnly;
    m.add_spring(s);
    m.restrain(i, Dof::Uz);
    m.restrain(i, Dof::Rx);
  }
  m.restrain(0, Dof::Ux);
  m.add_load(springs / 2, {0, -down_force, 0});
  m.add_load(springs - 1, Vector3d::Zero(), {0, 0, moment});
  return m;
}

void expect_complementarity(const Model& m, const Solution& s, double tol) {
  double total = 0.0;
  for (std::size_t i = 0; i < m.springs().size(); ++i) {
    const double p = spring_penetration(m.springs()[i], s.displacement);
    if (s.contact.active[i]) {
      EXPECT_GE(s.spring_force_N[i], -m.springs()[i].stiffness_N_per_m * tol)
          << "spring " << i << " pulls";
    } else {
      EXPECT_LE(p, tol) << "open spring " << i << " penetrates";
      EXPECT_EQ(s.spring_force_N[i], 0.0);
    }
    total += s.spring_force_N[i];
  }
  EXPECT_NEAR(total, 800.0, 1e-8 * 800.0);  // vertical equilibrium with the down force
}

TEST(Contact, PartialLiftOffSatisfiesComplementarityAndEquilibrium) {
  const Model m = beam_on_bed(21, 120.0, 800.0);
  StaticSolver solver(m);
  const Solution s = solver.solve();
  EXPECT_TRUE(s.contact.converged);
  EXPECT_GT(s.contact.active_count, 2);
  EXPECT_LT(s.contact.active_count, 21);  // the moment lifts one end
  EXPECT_LE(s.contact.max_tension_N, 0.0);
  expect_complementarity(m, s, 1e-12);
}

TEST(Contact, RankUpdatesGiveTheSameAnswerAsRefactorisation) {
  const Model m = beam_on_bed(41, 150.0, 800.0);
  ContactOptions refactor_only;
  refactor_only.max_update_rank = 0;
  ContactOptions updates;
  updates.max_update_rank = 1000;
  StaticSolver a(m, refactor_only), b(m, updates);
  const Solution sa = a.solve(), sb = b.solve();
  EXPECT_EQ(sa.contact.active, sb.contact.active);
  EXPECT_LT((sa.displacement - sb.displacement).norm(), 1e-9 * sa.displacement.norm());
  EXPECT_EQ(sa.contact.rank_updates, 0);
  EXPECT_GT(sb.contact.rank_updates, 0);
  // A changed load from the previous state: updates and refactorisation still agree.
  Eigen::VectorXd f = m.load_vector();
  f[6 * 40 + 5] = -150.0;  // reverse the end moment: the other end lifts
  const Solution ta = a.solve(f), tb = b.solve(f);
  EXPECT_EQ(ta.contact.active, tb.contact.active);
  EXPECT_LT((ta.displacement - tb.displacement).norm(), 1e-9 * ta.displacement.norm());
}

TEST(Contact, WarmStartWithTheSameLoadNeedsNoFactorisation) {
  StaticSolver solver(beam_on_bed(21, 120.0, 800.0));
  solver.solve();
  const Solution again = solver.solve();
  EXPECT_EQ(again.contact.iterations, 1);
  EXPECT_EQ(again.contact.factorizations, 0);
  EXPECT_EQ(again.contact.rank_updates, 0);
}

TEST(Contact, IterationCapIsAContactError) {
  ContactOptions o;
  o.max_iterations = 1;
  StaticSolver solver(beam_on_bed(21, 120.0, 800.0), o);
  try {
    solver.solve();
    FAIL() << "expected ContactError";
  } catch (const ContactError& e) {
    EXPECT_NE(std::string(e.what()).find("did not converge"), std::string::npos) << e.what();
  }
}

TEST(Contact, LoadThatLiftsTheModelOffItsSupportsIsAMechanism) {
  // Upward force on a beam that only rests on compression-only springs.
  Model m = beam_on_bed(11, 0.0, -300.0);
  try {
    StaticSolver(m).solve();
    FAIL() << "expected MechanismError";
  } catch (const MechanismError& e) {
    EXPECT_NE(std::string(e.what()).find("translation along (0, 1, 0)"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace ringtwist::fea

namespace ringtwist::fea {
namespace {

// A rotational spring (Spring::rotational) at the tip of a cantilever under a torque T about
// its axis, in parallel with the beam's torsion: theta = T / (G J / L + k), for
// StaticSolver and the chain solver; its reported force is the moment k theta.
TEST(Contact, RotationalSpringCarriesItsShareOfATorque) {
  const double T = 20.0;
  const SectionProperties sec = test::test_section();
  const double GJ_L = test::steel().shear_modulus_Pa() * sec.J_m4 / kL;
  const double k = 2.0 * GJ_L;
  Model m;
  m.add_node({0, 0, 0});
  m.add_node({kL, 0, 0});
  m.add_beam(0, 1, sec, test::steel(), {0, 1, 0});
  m.clamp(0);
  m.add_load(1, {0, 0, 0}, {T, 0, 0});
  Spring s;
  s.node = 1;
  s.rotational = true;
  s.direction = {-1, 0, 0};  // the sign of the axis does not matter
  s.stiffness_N_per_m = k;
  m.add_spring(s);
  const double theta = T / (GJ_L + k);
  const Solution a = StaticSolver(m).solve();
  EXPECT_NEAR(a.rotation(1).x(), theta, 1e-12 * theta);
  EXPECT_NEAR(a.spring_force_N[0], -k * theta, 1e-9 * k * theta);
  const Solution b = ChainContactSolver(m).solve();
  EXPECT_NEAR(b.rotation(1).x(), theta, 1e-12 * theta);
  Spring bad = s;
  bad.kind = SpringKind::CompressionOnly;
  EXPECT_THROW(m.add_spring(bad), ModelError);
}

}  // namespace
}  // namespace ringtwist::fea
