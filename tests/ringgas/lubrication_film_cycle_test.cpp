// The film over a prescribed cycle (ringgas/lubrication/film_cycle.hpp) on the shipped 5.4 L
// V8 rings at 2000 rpm: the seed's findings (l. 688, Fig. 24-27) that the barrel top ring's
// film peaks near mid-stroke and is thinnest at the dead centres (the thinnest of all at firing
// TDC), and that the taper-faced second ring builds no hydrodynamic film on the downstroke.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "mesh/cross_section.hpp"
#include "ringgas/chamber_model.hpp"
#include "ringgas/lubrication/film_cycle.hpp"
#include "tests/mesh/test_rings.hpp"

namespace ringtwist::ringgas::lube {
namespace {

constexpr double kCrankcase = 101325.0;

// Bore 90.2 mm, stroke 105.8 mm, rod 169.1 mm, 2000 rpm, 2 inHg: the chamber pressure from
// the zero-dimensional engine cycle (docs/chamber_model.md, peak 4.4 MPa at 378 deg). The gas
// history given to the rings: the top ring has the chamber above and behind it (its groove
// follows the top land) and the crankcase below; the second ring a tenth of the chamber's
// excess above and behind it (a second land's level, seed Fig. 84), the crankcase below.
// SAE 30 (Vogel, Table 2) on a liner at 150 degC at the top ring's TDC and 100 degC at BDC;
// roughness 0.2 um (ring) and 0.3 um (liner).
struct Engine {
  ChamberCycle chamber;
  FilmCycleSetup setup;
  Engine() {
    const CrankGeometry crank{0.5 * 105.8e-3, 169.1e-3};
    chamber = run_chamber_model({}, 90.2e-3, crank, {}, 2000.0, 101325.0 - 2.0 * 3386.389);
    setup.crank = crank;
    setup.bore_m = 90.2e-3;
    setup.speed_rpm = 2000.0;
    setup.oil = vogel_constants(OilGrade::SAE30);
    setup.liner = linear_liner_temperature(423.15, 373.15, 105.8e-3);
  }
};

FilmCycleRing ring(const mesh::RingCase& rc, double depth) {
  FilmCycleRing r;
  r.profile = face_profile(mesh::make_cross_section(rc.section));
  r.film.asperity.sigma_m = combined_roughness_m(0.2e-6, 0.3e-6);
  r.film.asperity.contact_modulus_Pa =
      contact_modulus_Pa(rc.material.youngs_modulus_Pa, rc.material.poisson_ratio, 115e9, 0.26);
  r.tension_N = rc.tangential_force_N;
  r.depth_below_top_m = depth;
  return r;
}

// The sample at a crank angle [deg] (1 deg output).
const FilmCycleSample& at(const FilmCycleResult& r, double deg) {
  return r.samples[static_cast<std::size_t>(std::lround(deg))];
}

double max_h(const FilmCycleResult& r, double from, double to, double* where = nullptr) {
  double best = -1e9;
  for (double d = from; d <= to; d += 1.0)
    if (at(r, d).film.h_min_m > best) {
      best = at(r, d).film.h_min_m;
      if (where) *where = d;
    }
  return best;
}

TEST(FilmCycle, TopRingFilmPeaksAtMidStrokeAndIsThinnestAtTheDeadCentres) {
  Engine e;
  const PressureTrace* trace = &e.chamber.trace;
  e.setup.gas = [trace](double deg) {
    const double p = trace->pressure_Pa(deg);
    return FilmCycleGas{p, p, kCrankcase};
  };
  const FilmCycleResult r = run_film_cycle(e.setup, ring(test::top_ring(), 0.0));
  ASSERT_TRUE(r.converged);
  std::printf(
      "top ring: %d cycles, min h %.3f um at %.0f deg, max %.2f um at %.0f deg, "
      "FMEP %.2f kPa, %.1f W\n",
      r.cycles, r.min_h_m * 1e6, r.min_h_deg, r.max_h_m * 1e6, r.max_h_deg, r.fmep_Pa * 1e-3,
      r.friction_power_W);
  for (int stroke = 0; stroke < 4; ++stroke) {
    const double s0 = 180.0 * stroke, s1 = s0 + 180.0;
    double where = 0;
    const double peak = max_h(r, s0, s1, &where);
    std::printf("  stroke %d: peak %.2f um at %.0f deg; %.3f um at %.0f, %.3f um at %.0f\n", stroke,
                peak * 1e6, where, at(r, s0).film.h_min_m * 1e6, s0, at(r, s1).film.h_min_m * 1e6,
                s1);
    // The peak lies in the middle half of the stroke, where the piston is fast ...
    EXPECT_GT(where, s0 + 45.0);
    EXPECT_LT(where, s1 - 45.0);
    // ... and the film at both dead centres is less than half of it.
    EXPECT_LT(at(r, s0).film.h_min_m, 0.5 * peak);
    EXPECT_LT(at(r, s1).film.h_min_m, 0.5 * peak);
  }
  // The thinnest film of the cycle: at firing TDC, where the gas load is highest and the
  // piston stops (the squeeze film lags: just after it), in mixed lubrication.
  EXPECT_NEAR(r.min_h_deg, 360.0, 10.0);
  EXPECT_GT(at(r, r.min_h_deg).film.asperity_load_N_per_m,
            0.1 * at(r, r.min_h_deg).radial_load_N_per_m);
  // The friction work is the integral of the friction power: the quadrature state against
  // the trapezoid rule over the 1-degree samples (their error ~ 1 % at the dead centres' kinks).
  double work = 0.0;
  const double dt = 60.0 / 2000.0 / 360.0;  // 1 deg at 2000 rpm [s]
  for (std::size_t k = 0; k + 1 < r.samples.size(); ++k) {
    const auto power = [&](const FilmCycleSample& p) {
      return p.film.friction_power_W_per_m(p.sliding_velocity_m_s) * std::numbers::pi * 90.2e-3;
    };
    work += 0.5 * dt * (power(r.samples[k]) + power(r.samples[k + 1]));
  }
  EXPECT_NEAR(work / r.friction_work_J, 1.0, 0.01);
  EXPECT_GT(r.fmep_Pa, 0.0);
}

TEST(FilmCycle, TaperSecondRingBuildsNoFilmOnTheDownstroke) {
  Engine e;
  const PressureTrace* trace = &e.chamber.trace;
  e.setup.gas = [trace](double deg) {
    const double p = kCrankcase + 0.1 * (trace->pressure_Pa(deg) - kCrankcase);
    return FilmCycleGas{p, p, kCrankcase};
  };
  const FilmCycleResult r = run_film_cycle(e.setup, ring(test::second_ring(), 5e-3));
  ASSERT_TRUE(r.converged);
  const double sigma = combined_roughness_m(0.2e-6, 0.3e-6);
  double down_max = -1e9, down_film = 0.0, up_min = 1e9, up_film = 1e9;
  for (double s0 : {0.0, 360.0})  // intake and expansion: the piston (and ring) move down
    for (double d = s0 + 20.0; d <= s0 + 160.0; d += 1.0) {
      const FilmCycleSample& p = at(r, d);
      down_max = std::max(down_max, p.film.h_min_m);
      down_film = std::max(down_film, p.film.hydrodynamic_load_N_per_m / p.radial_load_N_per_m);
    }
  for (double s0 : {180.0, 540.0})  // compression and exhaust: up
    for (double d = s0 + 45.0; d <= s0 + 135.0; d += 1.0) {
      const FilmCycleSample& p = at(r, d);
      up_min = std::min(up_min, p.film.h_min_m);
      up_film = std::min(up_film, p.film.hydrodynamic_load_N_per_m / p.radial_load_N_per_m);
    }
  std::printf(
      "second ring: downstroke h <= %.3f um (film share <= %.1e), mid-upstroke "
      "h >= %.2f um (film share >= %.4f); FMEP %.2f kPa\n",
      down_max * 1e6, down_film, up_min * 1e6, up_film, r.fmep_Pa * 1e-3);
  // Downstroke: the asperities carry the ring; the nominal gap is below the roughness.
  EXPECT_LT(down_film, 1e-3);
  EXPECT_LT(down_max, 0.5 * sigma);
  // Upstroke: a full hydrodynamic film, many roughnesses thick.
  EXPECT_GT(up_film, 0.999);
  EXPECT_GT(up_min, 10.0 * sigma);
}

// The staggered film (film_track.hpp, the coupled cycle's default) against CVODE at a
// relative tolerance of 1e-9 on the same prescribed cycles (exact inputs, so only the
// integration differs): both rings' h_min at every degree within 5e-3 of (|h| + sigma) at the
// default 0.5-deg step (the step control aims the local error at 2e-3 of it; measured
// globally: top ring 1.2e-3 just after the cycle's start, second ring 3.1e-3 at 718 deg, where
// its film collapses toward firing TDC), less than 0.6 of that at 0.25 deg (measured 0.37), and
// the friction power within 5e-4 (measured 8e-5 and 4e-5).
TEST(FilmCycle, StaggeredFilmFollowsTheCvodeFilm) {
  Engine e;
  const PressureTrace* trace = &e.chamber.trace;
  const double sigma = combined_roughness_m(0.2e-6, 0.3e-6);
  struct Case {
    mesh::RingCase ring;
    double depth_m, share;  // the lands' share of the chamber's excess
  };
  for (const Case& c : {Case{test::top_ring(), 0.0, 1.0}, Case{test::second_ring(), 5e-3, 0.1}}) {
    const double share = c.share;
    e.setup.gas = [trace, share](double deg) {
      const double p = kCrankcase + share * (trace->pressure_Pa(deg) - kCrankcase);
      return FilmCycleGas{p, p, kCrankcase};
    };
    const FilmCycleRing fr = ring(c.ring, c.depth_m);
    e.setup.relative_tolerance = 1e-9;
    e.setup.staggered_step_deg = 0.0;
    const FilmCycleResult ref = run_film_cycle(e.setup, fr);
    ASSERT_TRUE(ref.converged);
    double error[2] = {0.0, 0.0};
    for (int i = 0; i < 2; ++i) {
      e.setup.staggered_step_deg = i == 0 ? 0.5 : 0.25;
      const FilmCycleResult st = run_film_cycle(e.setup, fr);
      ASSERT_TRUE(st.converged);
      ASSERT_EQ(st.samples.size(), ref.samples.size());
      double worst_deg = 0.0;
      for (std::size_t k = 0; k < st.samples.size(); ++k) {
        const double d = std::abs(st.samples[k].film.h_min_m - ref.samples[k].film.h_min_m) /
                         (std::abs(ref.samples[k].film.h_min_m) + sigma);
        if (d > error[i]) {
          error[i] = d;
          worst_deg = st.samples[k].crank_deg;
        }
      }
      EXPECT_NEAR(st.friction_power_W / ref.friction_power_W, 1.0, 5e-4) << i;
      std::printf("staggered %.2f deg: h error %.2e (at %.0f deg), power %+.2e\n",
                  e.setup.staggered_step_deg, error[i], worst_deg,
                  st.friction_power_W / ref.friction_power_W - 1.0);
    }
    EXPECT_LT(error[0], 5e-3);
    EXPECT_LT(error[1], 0.6 * error[0]);
  }
}

}  // namespace
}  // namespace ringtwist::ringgas::lube
