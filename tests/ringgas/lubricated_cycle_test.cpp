// The shipped 5.4 L V8 at 2000 rpm, 2 inHg with the ring-face oil film coupled into the cycle
// (docs/lubrication.md): the pack still conserves mass; the seed's film findings (l. 688,
// Fig. 24-27) now from the coupled cycle; friction power converges with the output step; the
// oil ring on its two rails.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "mesh/cross_section.hpp"
#include "mesh/ring_placement.hpp"
#include "ringgas/cycle_solver.hpp"
#include "shipped_engine.hpp"

namespace ringtwist::ringgas {
namespace {

EngineCase lubricated(double output_step_deg = 0.5) {
  EngineCase e = test::shipped_engine();
  e.lubrication.enabled = true;
  e.lubrication.liner_temperature = lube::linear_liner_temperature(440.0, 380.0, 0.1058);
  e.rings[1].depth_below_top_ring_m = 6e-3;
  e.rings[2].depth_below_top_ring_m = 12e-3;
  e.rings[2].face_land_width_m = 0.8e-3;  // three-piece oil ring: two 0.4 mm rails

  e.rings[2].face_edge_radius_m = 0.1e-3;
  e.cycle.output_step_deg = output_step_deg;
  return e;
}

const CycleResult& result() {
  static const CycleResult r = run_cycles(lubricated());
  return r;
}

const RingState& at(const CycleResult& r, std::size_t ring, double deg) {
  const double step = 720.0 / static_cast<double>(r.rows.size());
  return r.rows[static_cast<std::size_t>(std::lround(deg / step)) % r.rows.size()].rings[ring];
}

// The case across the speed range: every point converges and conserves mass. At 3000, 3250,
// 4000 and 4250 rpm the oil ring used to chatter at a flank and stop the run (100,000 events at
// one time): it had sunk into the flank unseen after a small rebound, and coming out (the gap
// opening) it was taken for an impact whose rebound sent it back in, the force pulling away
// at ~1e-7 N (pack_model.cpp, on_roots()).
// Both film couplings (docs/lubrication.md "Staggered film").
TEST(LubricatedCycle, RunsAcrossTheSpeedRange) {
  for (const bool staggered : {true, false})
    for (double rpm : {1000.0, 3000.0, 3250.0, 4000.0, 4250.0}) {
      EngineCase e = lubricated();
      e.speed_rpm = rpm;
      e.lubrication.staggered_film = staggered;
      CycleResult r;
      ASSERT_NO_THROW(r = run_cycles(e)) << rpm << " rpm, staggered " << staggered;
      EXPECT_TRUE(r.converged) << rpm << " rpm, staggered " << staggered;
      EXPECT_LT(r.mass_residual_rel, 1e-9) << rpm << " rpm, staggered " << staggered;
    }
}

// The staggered film (the default: each ring's h_min on its own 0.5-deg steps, the cycle
// interpolating its forces; ringgas/lubrication/film_track.hpp) against the monolithic one
// (h_min a CVODE state, every right-hand side solving every film; at these speeds its blow-by
// and powers within 2e-5, its thinnest films within 5e-4, of the same run at a relative
// tolerance of 1e-8: docs/lubrication.md "Staggered film"), at 2000 rpm and at 5000 rpm, where
// the top and second rings collapse near firing TDC, leave the liner and return within ~2
// deg: blow-by within 1e-3 (measured 2.3e-4 and 7.5e-4; ~9e-3 at 5000 rpm before the step
// control took the chord of the film's centre of load into account), each ring's friction
// power within 2e-3 (measured <= 6.9e-4) and thinnest film within 1e-2 of (|h| + sigma)
// (measured <= 1.4e-3).
TEST(LubricatedCycle, StaggeredFilmAgreesWithTheMonolithicOne) {
  const double sigma = lube::combined_roughness_m(0.2e-6, 0.3e-6);
  for (double rpm : {2000.0, 5000.0}) {
    EngineCase e = lubricated();
    e.speed_rpm = rpm;
    const CycleResult st = run_cycles(e);
    e.lubrication.staggered_film = false;
    const CycleResult mono = run_cycles(e);
    ASSERT_TRUE(st.converged && mono.converged) << rpm;
    EXPECT_NEAR(st.blowby_kg_per_cycle / mono.blowby_kg_per_cycle, 1.0, 1e-3) << rpm;
    std::printf("%.0f rpm: blow-by %+.1e", rpm,
                st.blowby_kg_per_cycle / mono.blowby_kg_per_cycle - 1.0);
    for (std::size_t k = 0; k < 3; ++k) {
      EXPECT_NEAR(st.friction_power_W[k] / mono.friction_power_W[k], 1.0, 2e-3) << rpm << k;
      double h_st = 1.0, h_mono = 1.0;
      for (const CycleRow& row : st.rows) h_st = std::min(h_st, row.rings[k].film_h_min_m);
      for (const CycleRow& row : mono.rows) h_mono = std::min(h_mono, row.rings[k].film_h_min_m);
      EXPECT_NEAR(h_st, h_mono, 1e-2 * (std::abs(h_mono) + sigma)) << rpm << k;
      std::printf(", ring %zu power %+.1e film %+.1e", k,
                  st.friction_power_W[k] / mono.friction_power_W[k] - 1.0,
                  (h_st - h_mono) / (std::abs(h_mono) + sigma));
    }
    std::printf("\n");
  }
}

// The shipped engine with the film switched on and nothing else: its oil ring's face is flat
// across the rails, its film sits near its balance in mixed lubrication (0.64 um, 1.8 sigma)
// with nothing restoring h, so every step's Newton stopping error used to add up: at 0.5-deg
// steps the oil ring's friction power came out 0.7 % below the monolithic film's, at 0.1 deg
// 4 %. Now within 2e-3 at both (measured -2e-5 and -7e-5).
TEST(LubricatedCycle, StaggeredFilmDoesNotDriftOnAFlatFace) {
  EngineCase e = test::shipped_engine();
  e.lubrication.enabled = true;
  e.lubrication.staggered_film = false;
  const CycleResult mono = run_cycles(e);
  e.lubrication.staggered_film = true;
  for (double step : {0.5, 0.1}) {
    e.lubrication.film_step_deg = step;
    const CycleResult st = run_cycles(e);
    ASSERT_TRUE(st.converged && mono.converged) << step;
    for (std::size_t k = 0; k < 3; ++k)
      EXPECT_NEAR(st.friction_power_W[k] / mono.friction_power_W[k], 1.0, 2e-3) << step << k;
    std::printf("film step %.1f deg: oil ring power %+.1e\n", step,
                st.friction_power_W[2] / mono.friction_power_W[2] - 1.0);
  }
}

// A run over part of the cycle (as the deactivation study's, from 360 to 720 deg) starts its
// staggered films at its own first angle: from the same state, the friction power of that half
// agrees with the monolithic film's within 2e-3 (measured <= 7.3e-5) and the films' end state
// h_min / sigma within 1e-2 of (|y| + 1) (measured <= 2.2e-3).
TEST(LubricatedCycle, StaggeredFilmStartsAtAPartCyclesFirstAngle) {
  EngineCase e = lubricated();
  const CycleResult full = run_cycles(e);
  // The state at 360 deg of the periodic cycle: run the first half from its start.
  CycleStepper first(e, full.chamber.trace);
  const CycleStart mid = first.run(full.periodic_start, false, 0.0, 360.0).end;
  CycleResult half[2];
  for (int i = 0; i < 2; ++i) {
    e.lubrication.staggered_film = i == 0;
    CycleStepper stepper(e, full.chamber.trace);
    half[i] = stepper.run(mid, true, 360.0, 720.0);
  }
  const PackStateLayout layout = first.model().layout();
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_NEAR(half[0].friction_power_W[k] / half[1].friction_power_W[k], 1.0, 2e-3) << k;
    const double y0 = half[0].end.state[layout.ring_film[k]],
                 y1 = half[1].end.state[layout.ring_film[k]];
    EXPECT_NEAR(y0, y1, 1e-2 * (std::abs(y1) + 1.0)) << k;  // y = h_min / sigma
    std::printf("ring %zu: power %+.1e, end film %+.1e sigma\n", k,
                half[0].friction_power_W[k] / half[1].friction_power_W[k] - 1.0, y0 - y1);
  }
}

// At 5000 rpm the top and second rings lose their radial load near firing TDC (the gas below
// and on the face beats the gas behind them: collapse) and leave the liner. Their films stop
// at the rings' back clearance in the groove (ring_film.hpp, "Travel limit"); without it they
// ran to 30-35 mm at +-1e9 sigma/s: 141,667 steps instead of ~17,500, blow-by 3.0 instead of
// 10.5 mg/cycle (the same case with Eq. 12-13 friction: 10.9) and a negative friction power
// at 6000 rpm.
TEST(LubricatedCycle, ACollapsedRingsFilmStopsAtItsBackClearance) {
  EngineCase e = lubricated();
  e.speed_rpm = 5000.0;
  const CycleResult r = run_cycles(e);
  ASSERT_TRUE(r.converged);
  for (std::size_t k = 0; k < e.rings.size(); ++k) {
    const mesh::RingCase& ring = e.rings[k].ring;
    const mesh::CrossSection cs = mesh::make_cross_section(ring.section);
    const double r_in = mesh::ring_placement(ring, cs).inner_radius_m +
                        std::min(cs.inner_top.x(), cs.inner_bottom.x());
    const double travel = r_in - 0.5 * ring.groove.root_diameter_m;
    double h_max = 0.0;
    for (const CycleRow& row : r.rows) h_max = std::max(h_max, row.rings[k].film_h_min_m);
    EXPECT_LE(h_max, travel * (1.0 + 1e-9)) << "ring " << k;
    EXPECT_GT(r.friction_power_W[k], 0.0) << "ring " << k;
  }
  EXPECT_LT(r.ode.steps, 60000);  // measured 17,526
  EngineCase off = e;
  off.lubrication.enabled = false;
  const double b_off = run_cycles(off).blowby_kg_per_cycle;
  EXPECT_NEAR(r.blowby_kg_per_cycle / b_off, 1.0, 0.15);  // measured 10.47 / 10.90 mg
}

TEST(LubricatedCycle, ConvergesAndConservesMass) {
  const CycleResult& r = result();
  EXPECT_TRUE(r.converged);
  EXPECT_LE(r.mass_residual_rel, 1e-9);
  for (std::size_t k = 0; k < 3; ++k)
    for (const CycleRow& row : r.rows) {
      EXPECT_TRUE(std::isfinite(row.rings[k].film_h_min_m));
      EXPECT_GT(row.rings[k].film_wetted_width_m, -1e-15);
    }
}

// Two cycles from cold (the least run_cycles() runs), and that is the periodic state: two more
// cycles from its end change the state by less than the tolerance each, and blow-by and
// friction power per ring by less than 1e-4 with the monolithic film (measured 3e-5 and 7e-6),
// 3e-4 with the staggered one (its nodes depend on the step ends the integrator took, so its
// cycles scatter by ~1e-4 in blow-by: 1.3-1.6e-4 measured from the second to the third, <=
// 5e-5 in power). It used to take four: the oil ring's lift-off root from its upper flank fired at
// ~505 deg of the second cycle, but the force re-evaluated at the root fell a rounding short of
// the adhesion, so the ring stayed seated with 36 N pulling it off for 200 deg and ended the
// cycle on the wrong flank.
TEST(LubricatedCycle, ConvergesInTwoCyclesToThePeriodicState) {
  for (const bool staggered : {true, false}) {
    EngineCase e = lubricated();
    e.lubrication.staggered_film = staggered;
    const CycleResult r = run_cycles(e);
    EXPECT_EQ(r.cycles, 2);
    const double tol = staggered ? 3e-4 : 1e-4;
    CycleStepper more(e, r.chamber.trace);
    CycleStart start = r.end;
    for (int c = 0; c < 2; ++c) {
      const CycleResult next = more.run(start);
      EXPECT_LE(next.cycle_change.front(), 1.0) << c << staggered;
      EXPECT_NEAR(next.blowby_kg_per_cycle / r.blowby_kg_per_cycle, 1.0, tol) << c << staggered;
      for (std::size_t k = 0; k < 3; ++k)
        EXPECT_NEAR(next.friction_power_W[k] / r.friction_power_W[k], 1.0, tol)
            << c << k << staggered;
      start = next.end;
    }
  }
}

// Eq. 15 over the first three cycles from cold: a no-twist ring on its upper flank
// (x = clearance) is never pulled down by more than the adhesion holds, nor one on its lower
// flank (x = 0) pushed up by more (output rows; a margin of 1e-3 of the force for the root's
// location between rows). Fails without the rising-root lift-off (second cycle, 510-720 deg).
TEST(LubricatedCycle, NoRingStaysSeatedWhileItsForcePullsItOff) {
  const EngineCase e = lubricated();
  CycleStepper stepper(e, result().chamber.trace);
  const PackModel& m = stepper.model();
  CycleStart start = stepper.cold_start();
  for (int cycle = 1; cycle <= 3; ++cycle) {
    const CycleResult r = stepper.run(start);
    start = r.end;
    for (std::size_t k = 0; k < m.rings().size(); ++k) {
      if (!m.layout().has_motion(k)) continue;
      const PackRing& pr = m.rings()[k];
      const double Q_up = adhesion_force_N(pr.spec->adhesion_factor, pr.upper_film.wetted_area_m2);
      const double Q_low = adhesion_force_N(pr.spec->adhesion_factor, pr.lower_film.wetted_area_m2);
      for (const CycleRow& row : r.rows) {
        const RingState& s = row.rings[k];
        const double F = s.axial_force_N, margin = 1e-3 * std::abs(F) + 1e-9;
        if (s.position_m >= pr.clearance_m) {
          EXPECT_LE(-F, Q_up + margin) << cycle << " " << row.crank_angle_deg;
        }
        if (s.position_m <= 0.0) {
          EXPECT_LE(F, Q_low + margin) << cycle << " " << row.crank_angle_deg;
        }
      }
    }
  }
}

// Barrel top ring: thinnest at the dead centres, thickest near mid-stroke; the thinnest of all
// near firing TDC (the gas load behind the ring is largest there).
TEST(LubricatedCycle, TopRingFilmIsThinnestAtTheDeadCentres) {
  const CycleResult& r = result();
  for (double dc : {0.0, 180.0, 360.0, 540.0}) {
    const double mid = at(r, 0, dc + 90.0).film_h_min_m;
    EXPECT_LT(at(r, 0, dc).film_h_min_m, 0.5 * mid) << dc;
  }
  double h_min = 1e300, deg_min = 0;
  for (std::size_t i = 0; i < r.rows.size(); ++i)
    if (r.rows[i].rings[0].film_h_min_m < h_min) {
      h_min = r.rows[i].rings[0].film_h_min_m;
      deg_min = r.rows[i].crank_angle_deg;
    }
  EXPECT_NEAR(deg_min, 360.0, 20.0);
}

// Taper-faced second ring: on the downstroke the face diverges into the direction of motion,
// so it builds no hydrodynamic film (the asperities carry it); on the upstroke it does.
TEST(LubricatedCycle, TaperSecondRingBuildsNoFilmOnTheDownstroke) {
  const CycleResult& r = result();
  for (double deg : {60.0, 90.0, 120.0, 420.0, 450.0, 480.0, 600.0, 630.0}) {
    const RingState& s = at(r, 1, deg);
    const double total = s.film_hydrodynamic_load_N_m + s.film_asperity_load_N_m;
    if (deg < 540.0) {  // piston moving down
      EXPECT_LT(s.film_hydrodynamic_load_N_m, 0.01 * total) << deg;
    } else {  // up
      EXPECT_GT(s.film_hydrodynamic_load_N_m, 0.5 * total) << deg;
    }
  }
}

// Friction power per ring is the cycle mean of -F v; halving the output step (the quadrature
// of that mean; the integration is the same) changes it by less than 0.5 %.
TEST(LubricatedCycle, FrictionPowerConvergesWithTheOutputStep) {
  const CycleResult& r = result();
  const CycleResult fine = run_cycles(lubricated(0.25));
  const EngineCase e = lubricated();
  const double displacement =
      0.25 * std::numbers::pi * e.bore_m * e.bore_m * 2 * e.crank.crank_radius_m;
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_GT(r.friction_power_W[k], 0.0) << k;  // friction only takes energy
    EXPECT_NEAR(fine.friction_power_W[k] / r.friction_power_W[k], 1.0, 5e-3) << k;
    // FMEP: the friction work per cycle (two revolutions) over the displacement.
    EXPECT_NEAR(r.fmep_Pa[k], r.friction_power_W[k] * (120.0 / e.speed_rpm) / displacement,
                1e-9 * r.fmep_Pa[k]);
  }
}

// Against Eq. 12-13 (lubrication off): the gas flows change little (the film moves the
// liner's reaction and adds the face's pressure, not the flank sealing), the friction differs.
TEST(LubricatedCycle, BlowByStaysCloseToTheUnlubricatedCycle) {
  EngineCase off = lubricated();
  off.lubrication.enabled = false;
  const CycleResult dry = run_cycles(off);
  EXPECT_NEAR(result().blowby_kg_per_cycle / dry.blowby_kg_per_cycle, 1.0, 0.25);
}

}  // namespace
}  // namespace ringtwist::ringgas
