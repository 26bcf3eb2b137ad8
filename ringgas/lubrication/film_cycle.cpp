#include "ringgas/lubrication/film_cycle.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "ringgas/lubrication/film_track.hpp"
#include "ringgas/ode_integrator.hpp"

namespace ringtwist::ringgas::lube {

namespace {

constexpr double kPi = std::numbers::pi;

class FilmCycleSystem : public OdeSystem {
 public:
  FilmCycleSystem(const FilmCycleSetup& s, const FilmCycleRing& r)
      : s_(s), r_(r), film_(r.profile, r.film), omega_(s.speed_rpm * 2.0 * kPi / 60.0) {}

  [[nodiscard]] int size() const override { return 2; }
  [[nodiscard]] std::vector<int> quadrature_components() const override { return {1}; }
  [[nodiscard]] double omega() const { return omega_; }

  RingFilmInputs inputs(double t, double h) const {
    const double theta = omega_ * t, deg = theta * 180.0 / kPi;
    const FilmCycleGas g = s_.gas(deg);
    const double H = r_.profile.width_m(), zc = r_.profile.contact_z_m - r_.profile.bottom_z_m();
    RingFilmInputs in;
    in.h_min_m = h;
    in.twist_rad = r_.twist ? r_.twist(deg) : 0.0;
    in.sliding_velocity_m_s = -omega_ * piston_distance_d1(s_.crank, theta);
    in.p_above_Pa = g.above_Pa;
    in.p_below_Pa = g.below_Pa;
    in.radial_load_N_per_m = 2.0 * r_.tension_N / s_.bore_m + g.behind_Pa * H -
                             (g.above_Pa * (H - zc) + g.below_Pa * zc);
    const double x = piston_distance_m(s_.crank, theta) + r_.depth_below_top_m;
    in.viscosity_Pa_s = viscosity_Pa_s(s_.oil, s_.liner.at(x));
    return in;
  }

  bool rhs(double t, const double* y, double* dydt) override {
    const double sigma = r_.film.asperity.sigma_m, h = sigma * y[0];
    if (!std::isfinite(h) || y[0] < -50.0) return false;  // a wild Newton iterate: retry
    const RingFilmInputs in = inputs(t, h);
    const RingFilmResult res = film_.film_rates(in);
    dydt[0] = res.dh_min_dt_m_s / sigma;
    dydt[1] = res.friction_power_W_per_m(in.sliding_velocity_m_s) * kPi * s_.bore_m;
    return std::isfinite(dydt[0]) && std::isfinite(dydt[1]);
  }

  RingFilm& film() { return film_; }

 private:
  const FilmCycleSetup& s_;
  const FilmCycleRing& r_;
  RingFilm film_;
  double omega_;
};

void validate_setup(const FilmCycleSetup& s, const FilmCycleRing& r) {
  validate(s.crank);
  validate(s.liner);
  validate(r.profile);
  if (!(s.bore_m > 0.0) || !(s.speed_rpm > 0.0) || !s.gas)
    throw std::invalid_argument("run_film_cycle: need bore > 0, speed > 0 and a gas history");
  if (!(s.output_step_deg > 0.0) || s.output_step_deg > 90.0 || s.max_cycles < 1)
    throw std::invalid_argument("run_film_cycle: output step in (0, 90] deg, >= 1 cycle");
  if (!(r.tension_N >= 0.0)) throw std::invalid_argument("run_film_cycle: tension must be >= 0");
  if (!(s.staggered_step_deg >= 0.0 && s.staggered_step_deg <= 2.0))
    throw std::invalid_argument("run_film_cycle: staggered step in [0, 2] deg (0: CVODE)");
}

// The output sample at time t [s] (crank angle deg) with the film at h [m].
FilmCycleSample sample_at(FilmCycleSystem& sys, double t, double h, double deg) {
  const RingFilmInputs in = sys.inputs(t, h);
  FilmCycleSample smp;
  smp.crank_deg = deg;
  smp.sliding_velocity_m_s = in.sliding_velocity_m_s;
  smp.viscosity_Pa_s = in.viscosity_Pa_s;
  smp.radial_load_N_per_m = in.radial_load_N_per_m;
  smp.film = sys.film().film_rates(in);
  return smp;
}

// One cycle of the staggered film from y = h_min / sigma at 0 deg: the output samples, the
// friction work [J] (trapezoidal on them) and y at the cycle's end.
double staggered_cycle(const FilmCycleSetup& s, const FilmCycleRing& r, FilmCycleSystem& sys,
                       int steps, double period_s, double& y,
                       std::vector<FilmCycleSample>& samples) {
  const double sigma = r.film.asperity.sigma_m, step_s = period_s * s.staggered_step_deg / 720.0;
  FilmTrack track;
  track.start(sys.film(), 0.0, sigma * y, step_s, 4.0 * step_s, sys.inputs(0.0, sigma * y));
  double work = 0.0, last_power = 0.0;
  for (int k = 0; k <= steps; ++k) {
    const double t = period_s * k / steps;
    while (track.last_time_s() < t)
      track.step(sys.film(), [&sys](double T) { return sys.inputs(T, 0.0); });
    const FilmCycleSample smp = sample_at(sys, t, track.at(t).h_min_m, 720.0 * k / steps);
    const double power = smp.film.friction_power_W_per_m(smp.sliding_velocity_m_s) * kPi * s.bore_m;
    if (k > 0) work += 0.5 * (power + last_power) * period_s / steps;
    last_power = power;
    samples.push_back(smp);
  }
  y = track.at(period_s).h_min_m / sigma;
  return work;
}
}  // namespace

FilmCycleResult run_film_cycle(const FilmCycleSetup& s, const FilmCycleRing& r) {
  validate_setup(s, r);
  FilmCycleSystem sys(s, r);
  const double sigma = r.film.asperity.sigma_m, T = 4.0 * kPi / sys.omega();
  // Start from the quasi-static film at 0 deg.
  RingFilmInputs in0 = sys.inputs(0.0, 0.0);
  const double h0 = solve_ring_film(sys.film(), in0).h_min_m;
  std::vector<double> y = {h0 / sigma, 0.0};
  OdeOptions o;
  o.relative_tolerance = s.relative_tolerance;
  o.absolute_tolerance = {1e-6, 1e-9};  // h_min / sigma; friction work [J]
  o.max_step = T / 720.0;               // 1 deg
  OdeIntegrator ode(sys, o, 0.0, y);
  FilmCycleResult res;
  const int steps = static_cast<int>(std::round(720.0 / s.output_step_deg));
  for (int c = 1; c <= s.max_cycles; ++c) {
    res.samples.clear();
    double y_end = y[0];
    if (s.staggered_step_deg > 0.0) {
      res.friction_work_J = staggered_cycle(s, r, sys, steps, T, y_end, res.samples);
    } else {
      ode.reset(0.0, y);
      ode.set_stop_time(T);
      for (int k = 0; k <= steps; ++k) {
        const double t = std::min(T * k / steps, T);
        const std::vector<double>& yk = k == 0 ? y : ode.advance_to(t);
        res.samples.push_back(sample_at(sys, t, sigma * yk[0], 720.0 * k / steps));
      }
      y_end = ode.state()[0];
      res.friction_work_J = ode.state()[1];
    }
    res.cycles = c;
    const bool periodic =
        std::abs(y_end - y[0]) < s.periodic_tolerance * std::max(std::abs(y_end), 1.0);
    y = {y_end, 0.0};
    if (periodic) {
      res.converged = true;
      break;
    }
  }
  const double Vd = 0.25 * kPi * s.bore_m * s.bore_m * 2.0 * s.crank.crank_radius_m;
  res.fmep_Pa = res.friction_work_J / Vd;
  res.friction_power_W = res.friction_work_J * s.speed_rpm / 120.0;
  res.min_h_m = res.max_h_m = res.samples.front().film.h_min_m;
  for (const FilmCycleSample& p : res.samples) {
    if (p.film.h_min_m < res.min_h_m) {
      res.min_h_m = p.film.h_min_m;
      res.min_h_deg = p.crank_deg;
    }
    if (p.film.h_min_m > res.max_h_m) {
      res.max_h_m = p.film.h_min_m;
      res.max_h_deg = p.crank_deg;
    }
  }
  return res;
}

}  // namespace ringtwist::ringgas::lube
