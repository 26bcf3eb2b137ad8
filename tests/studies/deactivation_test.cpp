// The deactivated cylinder (studies/deactivation.hpp) on the shipped 5.4 L V8: exact
// bookkeeping with a sealed pack, mass conservation cycle by cycle with the real pack, the
// seed's findings (Ch. 3, l. 589-733: the pressure rise after the cut and its decay, the net
// flow falling over the first cycles, mass gained from a low reference angle and lost from a
// high one, one zero-net-flow angle near the seed's 53 deg), the same results on any number of
// threads, and clear errors.
#include "studies/deactivation.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "tests/ringgas/shipped_engine.hpp"

namespace ringtwist::studies {
namespace {

const ringgas::EngineCase& shipped() {
  return test::shipped_engine();
}

/// The shipped engine with no gas passing between chamber and pack (and no end gaps).
ringgas::EngineCase sealed() {
  ringgas::EngineCase e = shipped();
  e.top_land_flow_area_m2 = 0.0;
  for (ringgas::RingInPack& r : e.rings) r.end_gap_area_m2 = 0.0;
  return e;
}

/// Cylinder volume [m^3] at `deg`, from the crank formula here (not the study's).
double volume(const ringgas::EngineCase& e, double deg) {
  const double Ap = 0.25 * std::numbers::pi * e.bore_m * e.bore_m;
  const double r = e.crank.crank_radius_m, L = e.crank.rod_length_m;
  const double t = deg * std::numbers::pi / 180.0, s = std::sin(t);
  const double x = r * (1.0 - std::cos(t)) + L * (1.0 - std::sqrt(1.0 - (r / L) * (r / L) * s * s));
  return Ap * 2.0 * r / (e.chamber.model.compression_ratio - 1.0) + Ap * x;
}

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& ex) {
    return ex.what();
  }
  return "";
}

// --- exact bookkeeping with a sealed pack ---------------------------------------------------

// Nothing passes between chamber and pack: the trapped mass stays m_0 = p_ref V(theta_ref) /
// (R T_ref) exactly, every cycle's trace is the isentrope p_ref (V_ref / V)^1.4 (computed here
// from the crank formula; 1e-12 allows pow/exp round-off), and the exchange is exactly zero.
TEST(Deactivation, SealedPackSlowTransientKeepsTheMassAndTheIsentropeExactly) {
  const ringgas::EngineCase e = sealed();
  SlowTransientOptions o;
  o.cycles = 6;
  const SlowPoint p = run_slow_point(e, 1500, 90, o);
  ASSERT_TRUE(p.ok) << p.error;
  const double R = e.gas.gas_constant_J_per_kgK;
  EXPECT_NEAR(p.initial_mass_kg, 101325.0 * volume(e, 90) / (R * 320.0), 1e-12 * p.initial_mass_kg);
  for (const SlowCycle& c : p.cycles) {
    EXPECT_EQ(c.mass_kg, p.initial_mass_kg);
    EXPECT_EQ(c.exchange.forward_kg, 0.0);
    EXPECT_EQ(c.exchange.backward_kg, 0.0);
    EXPECT_NEAR(c.tdc_pressure_Pa, 101325.0 * std::pow(volume(e, 90) / volume(e, 0), 1.4),
                1e-12 * c.tdc_pressure_Pa);
    EXPECT_NEAR(c.bdc_pressure_Pa, 101325.0 * std::pow(volume(e, 90) / volume(e, 180), 1.4),
                1e-12 * c.bdc_pressure_Pa);
  }
  EXPECT_EQ(p.tdc_change_rel, 0.0);
  const ringgas::PressureTrace t = isentropic_trace(e, 90, 1.0, o);
  double worst = 0.0;
  for (std::size_t i = 0; i < t.angles_deg().size(); ++i)
    worst = std::max(
        worst,
        std::abs(t.pressures_Pa()[i] /
                     (101325.0 * std::pow(volume(e, 90) / volume(e, t.angles_deg()[i]), 1.4)) -
                 1.0));
  EXPECT_LT(worst, 1e-12);
  EXPECT_NEAR(t.pressure_Pa(90), 101325.0, 1e-9);
}

// Sealed and without wall heat, the trapped burned charge is an isentrope from EVO on: every
// chamber pressure the pack saw over the cut and the deactivated cycles (the traces assembled
// from the BDC-to-BDC chamber cycles onto the pack's cycles) satisfies p V^gamma = p_EVO
// V_EVO^gamma to RK4's error (1e-7 fails for a 1e-5 error in gamma or a misplaced sample),
// and the trapped mass never changes.
TEST(Deactivation, SealedPackFastTransientWithoutHeatLossKeepsPVGamma) {
  ringgas::EngineCase e = sealed();
  e.chamber.model.heat_transfer = false;
  FastTransientOptions o;
  o.cycles = 3;
  o.trace_step_deg = 0.5;
  const FastRun r = run_fast_speed(e, 1500, o);
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_EQ(r.cycles.size(), 4u);
  for (const FastCycle& c : r.cycles) {
    EXPECT_EQ(c.mass_kg, r.cycles[0].mass_kg);
    EXPECT_EQ(c.exchange.net_kg(), 0.0);
    EXPECT_EQ(c.wall_heat_loss_J, 0.0);
  }
  const double g = e.gas.gamma;
  const double invariant = r.evo_pressure_Pa * std::pow(volume(e, r.evo_deg), g);
  const TransientTrace& t = r.trace;
  ASSERT_EQ(t.crank_angle_deg.size(), std::size_t(1440 * 3 + 1080));  // 0 ... 540 + 720 N
  double worst = 0.0;
  std::size_t checked = 0;
  for (std::size_t i = 0; i < t.crank_angle_deg.size(); ++i) {
    const double a = t.crank_angle_deg[i];
    if (a < r.evo_deg) continue;
    worst = std::max(
        worst, std::abs(t.chamber_pressure_Pa[i] * std::pow(volume(e, a), g) / invariant - 1.0));
    ++checked;
  }
  EXPECT_GT(checked, 4000u);
  EXPECT_LT(worst, 1e-7);
  // The first deactivated peak: the EVO charge compressed to the clearance volume.
  EXPECT_NEAR(r.cycles[1].first_tdc_pressure_Pa,
              r.evo_pressure_Pa * std::pow(volume(e, r.evo_deg) / volume(e, 0), g),
              1e-7 * r.cycles[1].first_tdc_pressure_Pa);
}

// --- the real pack: mass, and the seed's findings --------------------------------------------

const FastTransientResult& fast() {
  static const FastTransientResult r = [] {
    FastTransientOptions o;
    o.speeds_rpm = {1500, 3500};
    o.manifold_vacuum_inHg = 2.0;
    TransientRunOptions ro;
    ro.threads = 2;
    return run_fast_transient(shipped(), o, ro);
  }();
  return r;
}

/// 1500 rpm at 0, 90 and 180 deg for `cycles` cycles (ctest runs each test in its own process:
/// the mass test takes 20 cycles, the seed's 500 are run once).
SlowTransientResult slow(int cycles) {
  SlowTransientOptions o;
  o.speeds = {{1500, {0, 90, 180}}};
  o.cycles = cycles;
  TransientRunOptions ro;
  ro.threads = 2;
  return run_slow_transient(shipped(), o, ro);
}

// What the chamber loses in a cycle (m_k - m_{k+1}, from the trapped masses of consecutive
// cycles) is what the pack's volumes gained (from their states) plus what went into the
// crankcase (from the path counters): to 1e-9 of the cycle's gross exchange with the chamber
// (measured: 3e-12 - 2e-10), and so over the whole transient to the sum of those bounds.
TEST(Deactivation, ChamberMassLostIsGainedByThePackAndCrankcaseCycleByCycle) {
  auto check = [](const std::vector<double>& mass, const std::vector<PackExchange>& x,
                  const std::string& what) {
    double worst = 0.0, total = 0.0, bound = 0.0;
    for (std::size_t k = 0; k + 1 < mass.size(); ++k) {
      const double lost = mass[k] - mass[k + 1];
      const double gained = x[k].pack_mass_change_kg + x[k].blowby_kg;
      const double gross = x[k].forward_kg + x[k].backward_kg;
      ASSERT_GT(gross, 0.0) << what << " cycle " << k;
      worst = std::max(worst, std::abs(lost - gained) / gross);
      total += gained;
      bound += 1e-9 * gross;
    }
    EXPECT_LT(worst, 1e-9) << what;
    EXPECT_NEAR(mass.front() - mass.back(), total, bound) << what;
    std::printf("%s: worst cycle residual %.2g of the gross exchange\n", what.c_str(), worst);
  };
  auto check_cycles = [&check](const auto& cycles, const std::string& what) {
    std::vector<double> m;
    std::vector<PackExchange> x;
    for (const auto& c : cycles) {
      m.push_back(c.mass_kg);
      x.push_back(c.exchange);
    }
    check(m, x, what);
  };
  for (const FastRun& f : fast().runs) {
    ASSERT_TRUE(f.ok) << f.error;
    check_cycles(f.cycles, "fast " + std::to_string(static_cast<int>(f.speed_rpm)) + " rpm");
  }
  for (const SlowPoint& p : slow(20).points) {
    ASSERT_TRUE(p.ok) << p.error;
    check_cycles(p.cycles, "slow " + std::to_string(static_cast<int>(p.reference_angle_deg)) + " deg");
  }
}

// Seed l. 587-589, 615: trapped after firing, the burned charge is compressed again and the next
// peak exceeds the firing one; heat loss then lowers every peak below the last, the steps
// shrinking (the 6th to 7th change is a fraction of the 1st to 2nd). l. 657: the net flow into
// the pack falls from the first deactivated cycle to the seventh (seed: the first is ~150 %
// larger at 1500 rpm; here 148 %; at 3500 rpm the seed has 80 %, here more, docs/deactivation.md).
// l. 665: less net flow over the seven cycles at 3500 than at 1500 rpm. And the pack's trace
// carries the chamber cycles at their crank angles.
TEST(Deactivation, FastTransientRisesAfterTheCutThenDecaysWithLessFlowEachCycle) {
  double total[2] = {0, 0};
  for (std::size_t s = 0; s < 2; ++s) {
    const FastRun& f = fast().runs[s];
    ASSERT_TRUE(f.ok) << f.error;
    ASSERT_EQ(f.cycles.size(), 8u);
    EXPECT_TRUE(f.firing_converged);
    EXPECT_GT(f.first_rise_rel(), 0.05) << f.speed_rpm;
    for (std::size_t k = 2; k < f.cycles.size(); ++k)
      EXPECT_LT(f.cycles[k].peak_pressure_Pa, f.cycles[k - 1].peak_pressure_Pa) << k;
    const auto step = [&](std::size_t k) {
      return f.cycles[k].peak_pressure_Pa - f.cycles[k + 1].peak_pressure_Pa;
    };
    EXPECT_LT(step(6), 0.2 * step(1)) << f.speed_rpm;
    EXPECT_GT(f.cycles[1].exchange.net_kg(), 1.5 * f.cycles[7].exchange.net_kg()) << f.speed_rpm;
    for (std::size_t k = 1; k < f.cycles.size(); ++k) total[s] += f.cycles[k].exchange.net_kg();
    // The pack saw each chamber cycle where it belongs: its TDC pressures (from the closed
    // chamber's samples) are the trace's at 720 k and 720 k + 360 deg (the pack's rows).
    const TransientTrace& t = f.trace;
    for (std::size_t k = 1; k < f.cycles.size(); ++k)
      for (const auto& [deg, p] :
           {std::pair{720.0 * static_cast<double>(k), f.cycles[k].first_tdc_pressure_Pa},
            std::pair{720.0 * static_cast<double>(k) + 360.0,
                      f.cycles[k].second_tdc_pressure_Pa}}) {
        const auto i = static_cast<std::size_t>(std::lround(deg));  // 1 deg trace step
        ASSERT_LT(i, t.crank_angle_deg.size());
        EXPECT_NEAR(t.crank_angle_deg[i], deg, 1e-9);
        EXPECT_NEAR(t.chamber_pressure_Pa[i], p, 1e-9 * p) << f.speed_rpm << " rpm, " << deg;
      }
    std::printf(
        "%.0f rpm: rise %+.1f %%, decay over the cycles %+.1f %%, net flow first / 7th %.2f\n",
        f.speed_rpm, 100 * f.first_rise_rel(), 100 * f.decay_rel(),
        f.cycles[1].exchange.net_kg() / f.cycles[7].exchange.net_kg());
  }
  const FastRun& low = fast().runs[0];
  EXPECT_NEAR(low.cycles[1].exchange.net_kg() / low.cycles[7].exchange.net_kg(), 2.5, 0.5);
  EXPECT_LT(total[1], total[0]);
}

// Seed l. 714-724, Fig. 29-30: from reference angle 0 the chamber gains gas and its TDC and BDC
// pressures rise over the 500 cycles; from 90 and 180 deg it loses gas and they fall. Each
// transient moves toward the zero-net-flow state without passing it (seed l. 728): the TDC
// pressure from 0 deg stays below, from 90 and 180 deg above, that of the isentrope through
// p_ref at the zero-net-flow angle. The changes are not the seed's < 7 % and < 1.5 %: this
// pack exchanges ~0.1-3 mg per cycle (docs/deactivation.md); per cycle they stay below 1 % of
// the charge, the premise of coupling cycle by cycle.
TEST(Deactivation, SlowTransientGainsFromLowAndLosesFromHighReferenceAngles) {
  const SlowTransientResult r = slow(500);
  ASSERT_EQ(r.points.size(), 3u);
  ASSERT_EQ(r.zero_net_flow.size(), 1u);
  const ZeroNetFlow& z = r.zero_net_flow.front();
  ASSERT_TRUE(z.ok) << z.error;
  const ringgas::EngineCase& e = shipped();
  for (const SlowPoint& p : r.points) {
    ASSERT_TRUE(p.ok) << p.error;
    ASSERT_EQ(p.cycles.size(), 500u);
    const double first = p.cycles.front().tdc_pressure_Pa, last = p.cycles.back().tdc_pressure_Pa;
    const double zero_tdc = 101325.0 * std::pow(volume(e, z.angle_deg) / volume(e, 0), 1.4);
    if (p.reference_angle_deg == 0.0) {
      EXPECT_LT(p.total_net_kg, 0.0);
      EXPECT_GT(last, first);
      EXPECT_GT(p.bdc_change_rel, 0.0);
      EXPECT_LT(last, zero_tdc);
    } else {
      EXPECT_GT(p.total_net_kg, 0.0) << p.reference_angle_deg;
      EXPECT_LT(last, first) << p.reference_angle_deg;
      EXPECT_LT(p.bdc_change_rel, 0.0) << p.reference_angle_deg;
      EXPECT_GT(last, zero_tdc) << p.reference_angle_deg;
    }
    double per_cycle = 0.0;
    for (const SlowCycle& c : p.cycles)
      per_cycle = std::max(per_cycle, std::abs(c.exchange.net_kg()) / c.mass_kg);
    EXPECT_LT(per_cycle, 0.01) << p.reference_angle_deg;
    std::printf(
        "%3.0f deg: TDC %+.1f %% over 500 cycles (seed: %s), largest change per cycle %.2f %%\n",
        p.reference_angle_deg, 100 * p.tdc_change_rel,
        p.reference_angle_deg == 0.0 ? "< +7 %" : "> -1.5 %", 100 * per_cycle);
  }
}

// Seed l. 726, Fig. 31: over the reference angles 0, 30, ..., 180 deg at 1500 rpm the net flow
// per cycle changes sign once (gas gained below, lost above), and the angle of zero net flow
// (root finding on the periodic pack cycle) lies within 15 deg of the seed's 53 deg (here
// ~44 deg): the bracket, the root's residual (< 5 % of the bracket's values) and the
// interpolated estimate are checked too.
TEST(Deactivation, NetFlowCrossesZeroOnceNearTheSeedsAngle) {
  SlowTransientOptions o;
  o.cycles = 1;  // the sweep's periodic net flows and the root; no long transient
  TransientRunOptions ro;
  ro.threads = 2;
  const SlowTransientResult r = run_slow_transient(shipped(), o, ro);
  ASSERT_EQ(r.failed, 0);
  ASSERT_EQ(r.points.size(), 7u);
  int sign_changes = 0;
  for (std::size_t i = 0; i + 1 < r.points.size(); ++i)
    sign_changes += (r.points[i].periodic_net_kg < 0) != (r.points[i + 1].periodic_net_kg < 0);
  EXPECT_EQ(sign_changes, 1);
  EXPECT_LT(r.points.front().periodic_net_kg, 0.0);
  EXPECT_GT(r.points.back().periodic_net_kg, 0.0);
  ASSERT_EQ(r.zero_net_flow.size(), 1u);
  const ZeroNetFlow& z = r.zero_net_flow.front();
  ASSERT_TRUE(z.ok) << z.error;
  EXPECT_EQ(z.bracket_low_deg, 30.0);
  EXPECT_EQ(z.bracket_high_deg, 60.0);
  EXPECT_GT(z.angle_deg, 30.0);
  EXPECT_LT(z.angle_deg, 60.0);
  EXPECT_NEAR(z.angle_deg, 53.0, 15.0);
  EXPECT_GT(z.interpolated_deg, 30.0);
  EXPECT_LT(z.interpolated_deg, 60.0);
  const double scale =
      std::min(std::abs(r.points[1].periodic_net_kg), std::abs(r.points[2].periodic_net_kg));
  EXPECT_LT(std::abs(z.residual_net_kg), 0.05 * scale);
  std::printf("zero net flow at 1500 rpm: %.2f deg (seed 53 deg), %d evaluations\n", z.angle_deg,
              z.evaluations);
}

// An independent estimate of the slow transient's size, against which the seed's "< 7 % rise,
// < 1.5 % fall over 500 cycles" (l. 714-724) is checked (docs/deactivation.md): the end gaps
// of the three rings as orifices in series (isentropic nozzle flow, the case's K_c, air),
// quasi-steady, no volume between them, between the crankcase and the chamber's isentrope,
// integrated over the 720 deg cycle at 1500 rpm. With the chamber below the crankcase all cycle
// (reference angle 0) the lands follow the chamber slowly and the gap-only path rules: the
// pack's periodic inflow equals the estimate within 20 %. From 180 deg the lands fill during
// each compression and give part back (their volumes buffer the peaks), so the pack passes less
// than the quasi-steady series, but the same order: 40-100 % of it. The seed's figures allow
// 13 ug in and 25 ug out per cycle; the pack moves 0.83 mg in and 2.8 mg out (64 and 110 times
// more), the estimate 0.83 mg and 4.0 mg.
namespace orifice_estimate {
constexpr double kGamma = 1.4, kR = 287.0;
double flow(double Cd, double A, double p_up, double p_down, double T) {
  if (p_down >= p_up) return 0.0;
  const double crit = std::pow(2.0 / (kGamma + 1.0), kGamma / (kGamma - 1.0));
  const double r = std::max(p_down / p_up, crit);
  return Cd * A * p_up / std::sqrt(kR * T) *
         std::sqrt(2.0 * kGamma / (kGamma - 1.0) *
                   (std::pow(r, 2.0 / kGamma) - std::pow(r, (kGamma + 1.0) / kGamma)));
}
// The pressure behind an orifice passing m from p_up (bisection on the subsonic branch); -1 if
// m exceeds its choked flow.
double pressure_behind(double Cd, double A, double p_up, double m, double T) {
  const double p_crit = p_up * std::pow(2.0 / (kGamma + 1.0), kGamma / (kGamma - 1.0));
  if (m > flow(Cd, A, p_up, p_crit, T)) return -1.0;
  double lo = p_crit, hi = p_up;
  for (int k = 0; k < 100; ++k) {
    const double mid = 0.5 * (lo + hi);
    (flow(Cd, A, p_up, mid, T) > m ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}
// The steady flow through orifices in series (upstream first) from p_up to p_down.
double series_flow(double Cd, const std::vector<double>& areas, double p_up, double p_down,
                   double T) {
  if (p_down >= p_up) return 0.0;
  double lo = 0.0, hi = flow(Cd, *std::min_element(areas.begin(), areas.end()), p_up, 0.0, T);
  for (int k = 0; k < 100; ++k) {
    const double m = 0.5 * (lo + hi);
    double p = p_up;
    for (double A : areas)
      if (p > 0.0) p = pressure_behind(Cd, A, p, m, T);
    (p > p_down ? lo : hi) = m;
  }
  return 0.5 * (lo + hi);
}
}  // namespace orifice_estimate

TEST(Deactivation, SlowTransientExchangeIsTheSizeTheEndGapsPass) {
  const ringgas::EngineCase& e = shipped();
  SlowTransientOptions o;
  o.cycles = 1;
  std::vector<SlowPoint> points;  // one run per angle: no bracket, so no root finding
  for (double angle : {0.0, 180.0}) {
    o.speeds = {{1500.0, {angle}}};
    const SlowTransientResult r = run_slow_transient(e, o, {});
    ASSERT_EQ(r.points.size(), 1u);
    points.push_back(r.points.front());
  }
  std::vector<double> gaps;  // crankcase side first
  for (auto it = e.rings.rbegin(); it != e.rings.rend(); ++it) gaps.push_back(it->end_gap_area_m2);
  const double Cd = e.gas.discharge_coefficient, p_cc = e.crankcase_pressure_Pa;
  const double dt_per_deg = 60.0 / 1500.0 / 360.0, step = 0.25;
  for (const SlowPoint& p : points) {
    ASSERT_TRUE(p.ok) << p.error;
    double in = 0.0, out = 0.0;
    for (double deg = 0.0; deg < 720.0; deg += step) {
      const double pc = o.reference_pressure_Pa *
                        std::pow(volume(e, p.reference_angle_deg) / volume(e, deg), o.gamma);
      const std::vector<double> down(gaps.rbegin(), gaps.rend());
      in += orifice_estimate::series_flow(Cd, gaps, p_cc, pc, e.crankcase_temperature_K) *
            step * dt_per_deg;
      out += orifice_estimate::series_flow(Cd, down, pc, p_cc, e.rings[0].land_below_temperature_K) *
             step * dt_per_deg;
    }
    const double estimate = out - in, pack = p.periodic_net_kg;
    std::printf("%3.0f deg: periodic net %.4g mg/cycle, quasi-steady end-gap estimate %.4g mg\n",
                p.reference_angle_deg, pack * 1e6, estimate * 1e6);
    if (p.reference_angle_deg == 0.0) {
      EXPECT_NEAR(pack / estimate, 1.0, 0.2);
    } else {
      EXPECT_GT(pack / estimate, 0.4);
      EXPECT_LT(pack / estimate, 1.0);
    }
  }
}

// --- the study's contract ----------------------------------------------------------------------

// Items are computed the same way on any number of threads: the same numbers, bit for bit.
TEST(Deactivation, OneAndTwoThreadsGiveTheSameResults) {
  SlowTransientOptions o;
  o.speeds = {{1500, {0, 60, 90}}};
  o.cycles = 3;
  TransientRunOptions one, two;
  one.threads = 1;
  two.threads = 2;
  const SlowTransientResult a = run_slow_transient(shipped(), o, one);
  const SlowTransientResult b = run_slow_transient(shipped(), o, two);
  ASSERT_EQ(a.points.size(), b.points.size());
  for (std::size_t i = 0; i < a.points.size(); ++i) {
    EXPECT_EQ(a.points[i].periodic_net_kg, b.points[i].periodic_net_kg);
    for (std::size_t k = 0; k < a.points[i].cycles.size(); ++k) {
      EXPECT_EQ(a.points[i].cycles[k].mass_kg, b.points[i].cycles[k].mass_kg);
      EXPECT_EQ(a.points[i].cycles[k].exchange.backflow_kg,
                b.points[i].cycles[k].exchange.backflow_kg);
    }
  }
  ASSERT_EQ(a.zero_net_flow.size(), b.zero_net_flow.size());
  for (std::size_t i = 0; i < a.zero_net_flow.size(); ++i)
    EXPECT_EQ(a.zero_net_flow[i].angle_deg, b.zero_net_flow[i].angle_deg);
}

TEST(Deactivation, BadOptionsAndAMeasuredTraceAreClearErrors) {
  FastTransientOptions f;
  f.speeds_rpm = {3000, 1500};
  EXPECT_NE(message_of([&] { validate(f); }).find("fast.speeds_rpm"), std::string::npos);
  f = {};
  f.cycles = 0;
  EXPECT_NE(message_of([&] { validate(f); }).find("fast.cycles"), std::string::npos);
  SlowTransientOptions s;
  s.speeds = {{1500, {0, 400}}};
  EXPECT_NE(message_of([&] { validate(s); }).find("reference_angles_deg"), std::string::npos);
  s = {};
  s.gamma = 1.0;
  EXPECT_NE(message_of([&] { validate(s); }).find("slow.gamma"), std::string::npos);
  ringgas::EngineCase e = shipped();
  e.chamber.measured = isentropic_trace(e, 90, 1.0, SlowTransientOptions{});
  EXPECT_NE(
      message_of([&] { run_fast_transient(e, FastTransientOptions{}); }).find("chamber.source"),
      std::string::npos);
  // A failing point is recorded, not thrown: a speed the chamber model rejects.
  FastTransientOptions bad;
  bad.speeds_rpm = {1500};
  bad.manifold_vacuum_inHg = 28.9;  // 3.5 kPa: below the engine case's range
  const FastTransientResult r = run_fast_transient(shipped(), bad);
  ASSERT_EQ(r.runs.size(), 1u);
  EXPECT_FALSE(r.runs[0].ok);
  EXPECT_EQ(r.failed, 1);
  EXPECT_NE(r.runs[0].error.find("manifold"), std::string::npos) << r.runs[0].error;
}

}  // namespace
}  // namespace ringtwist::studies
