#include "ringgas/lubrication/film_track.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace ringtwist::ringgas::lube {

namespace {
constexpr int kMaxNewton = 80;
constexpr double kDeepest = 6.0;  // sigma
// The film's local error per step, relative to (|h| + sigma), and the shortest step (of the
// nominal one) below which a step is taken regardless (docs/lubrication.md "Staggered film").
constexpr double kStepTolerance = 2e-3;
constexpr double kOutputTolerance = 1e-2;
constexpr double kShortestStep = 1.0 / 4096.0;
// Newton's tolerance on h_min: 1e-6 of (sigma + |h|). Where nothing restores h (a flat
// face's squeeze film near its balance) the stopping errors add up over the steps: with 1e-5
// the base 5.4 L case's oil ring (lubrication on) lost 0.2 % of its friction power at 0.5-deg
// steps, and more at shorter ones.
constexpr double kNewtonTolerance = 1e-6;

FilmTrackValues values_of(const FilmNode& n) {
  FilmTrackValues v = film_values(n.result);
  v.h_min_m = n.h_min_m;  // the node's state (the result is that of the last Newton iterate)
  return v;
}

FilmTrackValues blend(const FilmTrackValues& a, const FilmTrackValues& b, double w) {
  auto mix = [w](double x, double y) { return x + w * (y - x); };
  return {mix(a.h_min_m, b.h_min_m),
          mix(a.dh_min_dt_m_s, b.dh_min_dt_m_s),
          mix(a.hydrodynamic_load_N_per_m, b.hydrodynamic_load_N_per_m),
          mix(a.asperity_load_N_per_m, b.asperity_load_N_per_m),
          mix(a.hydrodynamic_friction_N_per_m, b.hydrodynamic_friction_N_per_m),
          mix(a.pressure_axial_N_per_m, b.pressure_axial_N_per_m),
          mix(a.load_centre_z_m, b.load_centre_z_m),
          mix(a.wetted_width_m, b.wetted_width_m)};
}
}  // namespace

FilmTrackValues film_values(const RingFilmResult& r) {
  return {r.h_min_m,
          r.dh_min_dt_m_s,
          r.hydrodynamic_load_N_per_m,
          r.asperity_load_N_per_m,
          r.hydrodynamic_friction_N_per_m,
          r.pressure_axial_N_per_m,
          r.load_centre_z_m,
          r.wetted_width_m};
}

double FilmTrack::first_time_s() const {
  return nodes_.front().t_s;
}
double FilmTrack::last_time_s() const {
  return node(0).t_s;
}

void FilmTrack::start(RingFilm& film, double t_s, double h_min_m, double step_s, double kept_s,
                      RingFilmInputs in) {
  if (!(step_s > 0.0)) throw std::invalid_argument("FilmTrack: the film step must be > 0");
  t0_ = t_s;
  step_ = step_s;
  next_step_ = 0.25 * step_s;
  kept_ = std::max(kept_s, 2.0 * step_s);
  count_ = 1;
  in.h_min_m = h_min_m;
  nodes_.assign(1, FilmNode{});
  FilmNode& n = nodes_.front();
  n.t_s = t_s;
  n.h_min_m = h_min_m;
  n.result = film.film_rates(in);
  // The first slope dV/dh by a forward difference.
  const double sigma = film.parameters().asperity.sigma_m;
  const double dh = 1e-3 * (sigma + std::abs(h_min_m));
  in.h_min_m = h_min_m + dh;
  const double V1 = film.film_rates(in).dh_min_dt_m_s;
  dV_dh_ = (V1 - n.result.dh_min_dt_m_s) / dh;
  if (!std::isfinite(dV_dh_)) dV_dh_ = 0.0;
}

bool FilmTrack::solve_step(RingFilm& film, RingFilmInputs& in, double base, double beta_H, double h,
                           FilmNode& out) {
  const double sigma = film.parameters().asperity.sigma_m;
  // The iterates stay within the film's range: no deeper than kDeepest sigma into the
  // asperities (their pressure there exceeds any ring's load) and no farther than the
  // film's travel limit.
  const double h_max = film.parameters().max_separation_m;
  const double h_lowest = -kDeepest * sigma,
               h_highest = std::isfinite(h_max) ? std::max(h_max, base) : INFINITY;
  h = std::clamp(h, h_lowest, h_highest);
  // Secant-Newton on r(h) = h - base - beta H V(h), safeguarded by the bracket [lo, hi] of
  // r's sign change: bisection when a secant step leaves it or does not halve it. V may jump
  // (the film's active set switches between nearby gaps, deep in asperity contact): then r has
  // no root, and the bracket closing on the jump within the tolerance ends the iteration at
  // its better end.
  // The first Newton step uses the last step's slope; acceptance is judged with slope 1
  // until a secant of this step is known (r' >= 1 where dV/dh <= 0, so |r| <= tol bounds the
  // distance to the root by tol), and only a secant of this step is kept for the next one
  // (not one that closed on a jump of V: ~ the jump over the tolerance).
  double slope = std::max(1.0 - beta_H * dV_dh_, 1.0), judge = 1.0;
  double h_prev = 0.0, r_prev = 0.0, lo = -INFINITY, hi = INFINITY, width = INFINITY;
  bool have_prev = false, fresh = false;
  RingFilmResult res_lo, res_hi;
  double r_lo = 0.0, r_hi = 0.0;
  auto accept = [&](double h_acc, const RingFilmResult& res, bool keep_slope) {
    out.h_min_m = h_acc;
    out.result = res;
    if (keep_slope && fresh) dV_dh_ = (1.0 - slope) / beta_H;
    return true;
  };
  for (int it = 0; it < kMaxNewton; ++it) {
    in.h_min_m = h;
    const RingFilmResult res = film.film_rates(in);
    const double r = h - base - beta_H * res.dh_min_dt_m_s;
    if (have_prev && h != h_prev) {
      const double s = (r - r_prev) / (h - h_prev);
      if (std::isfinite(s) && s > 0.0) {
        slope = judge = s;
        fresh = true;
      }
    }
    const double tol = kNewtonTolerance * (sigma + std::abs(h));
    // Accepted: h with the last Newton correction applied (free: no solve), so that the
    // iteration's stopping error does not add up over the steps where nothing restores h (the
    // base 5.4 L case's oil ring, a flat face in mixed lubrication, drifted by 5 % of h over a
    // cycle of 0.1-deg steps and lost 4 % of its friction power without it); the film result
    // is that of h.
    if (std::abs(r) / judge <= tol) return accept(h - r / slope, res, true);
    if (r < 0.0 && h > lo) {
      lo = h;
      r_lo = r;
      res_lo = res;
    }
    if (r > 0.0 && h < hi) {
      hi = h;
      r_hi = r;
      res_hi = res;
    }
    const bool bracketed = std::isfinite(lo) && std::isfinite(hi);
    if (bracketed && hi - lo <= tol) {
      return -r_lo <= r_hi ? accept(lo, res_lo, false) : accept(hi, res_hi, false);
    }
    double next = std::clamp(h - r / slope, h_lowest, h_highest);
    if (next == h) next = r > 0.0 ? std::max(h_lowest, h - tol) : std::min(h_highest, h + tol);
    if (bracketed && (!(next > lo && next < hi) || hi - lo > 0.5 * width)) next = 0.5 * (lo + hi);
    if (bracketed) width = hi - lo;
    have_prev = true;
    h_prev = h;
    r_prev = r;
    h = next;
  }
  out.h_min_m = h;
  return false;
}

void FilmTrack::step(RingFilm& film, const std::function<RingFilmInputs(double)>& inputs_at) {
  if (count_ == 0) throw std::logic_error("FilmTrack::step before start");
  const double sigma = film.parameters().asperity.sigma_m;
  const FilmNode a = node(0);
  for (;;) {
    // Steps end on the grid t0 + j H_nominal whenever they reach it (the cycle's output rows
    // are on it: a row then takes a node, not the chord between two); a remainder shorter than
    // the shortest step joins the next grid interval.
    double to_grid = t0_ + (std::floor((a.t_s - t0_) / step_ + 1e-6) + 1.0) * step_ - a.t_s;
    if (to_grid < kShortestStep * step_) to_grid += step_;
    const double H = next_step_ >= 0.999 * to_grid ? to_grid : next_step_;
    const double T = a.t_s + H;
    RingFilmInputs in = inputs_at(T);
    // h - base = beta H V(h): BDF2 with the step ratio w = H / H_last (variable-step form);
    // backward Euler for the first step, after a step more than twice the last, and after a
    // step that changed h by more than a quarter of (|h| + sigma) (a ring leaving the liner
    // or returning to it: BDF2's extrapolation would overshoot there).
    double w = 0.0;
    bool bdf2 = false;
    if (count_ >= 2) {
      const FilmNode& b = node(1);
      w = H / (a.t_s - b.t_s);
      bdf2 = w <= 2.05 && std::abs(a.h_min_m - b.h_min_m) <= 0.25 * (std::abs(a.h_min_m) + sigma);
    }
    double base = a.h_min_m, beta = 1.0, predicted = a.h_min_m + H * a.result.dh_min_dt_m_s;
    if (bdf2) {
      const double hb = node(1).h_min_m, d = 1.0 + 2.0 * w;
      const double base2 = ((1.0 + w) * (1.0 + w) * a.h_min_m - w * w * hb) / d;
      // Not past the travel limit (where V falls to 0): backward Euler stops short of it.
      if (!(base2 > film.parameters().max_separation_m)) {
        base = base2;
        beta = (1.0 + w) / d;
        predicted = a.h_min_m + w * (a.h_min_m - hb);
      }
    }
    FilmNode n;
    n.t_s = T;
    const bool converged = solve_step(film, in, base, beta * H, predicted, n);
    // The local error, estimated by half the distance from the explicit predictor (~h'' H^2
    // / 2: a conservative stand-in for BDF2's own, O(h''' H^3), while |h'''| H < |h''|), in
    // units of kStepTolerance x (|h| + sigma); the next step is sized for 1 (error ~ H^2),
    // a step above 4 is taken again shorter.
    double err =
        0.5 * std::abs(n.h_min_m - predicted) / (kStepTolerance * (std::abs(n.h_min_m) + sigma));
    // The cycle takes the film's axial force (shear + pressure) and its centre of load
    // between the nodes as the chords of their values, and the gas pressures and the
    // sliding speed move both even where h is steady (around firing TDC): their chord errors,
    // ~1/8 of their distance from the line through the last two nodes, in units of
    // kOutputTolerance x (|F| + 1 N/m) and x the face's width (|W| + 1 N/m) (the load's
    // moment about the face's bottom). The load centre's chord is what the blow-by at 5000
    // rpm is sensitive to: without this control it was 0.9 % off, 0.06 % with it.
    if (count_ >= 2) {
      const FilmNode& b = node(1);
      auto chord = [w](double fn, double fa, double fb) {
        return 0.125 * std::abs(fn - (fa + w * (fa - fb)));
      };
      auto axial = [](const FilmNode& m) {
        return m.result.hydrodynamic_friction_N_per_m + m.result.pressure_axial_N_per_m;
      };
      const double z0 = film.film().bottom_z_m(), width = film.film().top_z_m() - z0;
      auto load = [](const FilmNode& m) {
        return m.result.hydrodynamic_load_N_per_m + m.result.asperity_load_N_per_m;
      };
      auto moment = [&](const FilmNode& m) { return (m.result.load_centre_z_m - z0) * load(m); };
      const double Fn = axial(n);
      err =
          std::max({err, chord(Fn, axial(a), axial(b)) / (kOutputTolerance * (std::abs(Fn) + 1.0)),
                    chord(moment(n), moment(a), moment(b)) /
                        (kOutputTolerance * width * (std::abs(load(n)) + 1.0))});
    }
    const bool shortest = H <= kShortestStep * step_;
    if ((!converged || err > 4.0) && !shortest) {
      next_step_ = std::max(H * (converged ? std::max(0.1, 0.9 / std::sqrt(err)) : 0.25),
                            kShortestStep * step_);
      continue;
    }
    if (!converged) {
      char msg[200];
      std::snprintf(msg, sizeof msg,
                    "the oil film's staggered step to t = %.6g s did not converge in %d Newton "
                    "iterations (h_min %.3g um)",
                    T, kMaxNewton, n.h_min_m * 1e6);
      throw std::runtime_error(msg);
    }
    nodes_.push_back(n);
    while (nodes_.front().t_s < T - kept_) nodes_.pop_front();
    ++count_;
    // The next step from this one's size and error, also after a step cut short by the grid
    // (so at most twice the remainder: keeping the controller's earlier, longer proposal there
    // let the top ring's film on a prescribed cycle err by 1e-2 of (|h| + sigma) instead of
    // 1.2e-3, FilmCycle.StaggeredFilmFollowsTheCvodeFilm).
    const double factor = err > 0.0 ? std::clamp(0.9 / std::sqrt(err), 0.2, 2.0) : 2.0;
    next_step_ = std::max(H * factor, kShortestStep * step_);
    return;
  }
}

FilmTrackValues FilmTrack::at(double t_s) const {
  const int n = static_cast<int>(nodes_.size());
  if (n == 1) return values_of(node(0));
  auto between = [t_s](const FilmNode& a, const FilmNode& b) {
    return b.t_s > a.t_s ? blend(values_of(a), values_of(b), (t_s - a.t_s) / (b.t_s - a.t_s))
                         : values_of(b);
  };
  if (t_s >= node(0).t_s) return between(node(1), node(0));  // along the last two nodes
  for (int back = 0; back + 1 < n; ++back)
    if (t_s >= node(back + 1).t_s) return between(node(back + 1), node(back));
  return values_of(node(n - 1));
}

}  // namespace ringtwist::ringgas::lube
