#include "ringgas/lubrication/ring_film.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ringtwist::ringgas::lube {

namespace {
// The asperity table's range in lambda = h_min / sigma and step (below the range: the exact
// load; above kAsperityTableMax no node is closer than 8 sigma and the load is 0).
constexpr double kAsperityTableMin = -4.0, kAsperityTableMax = 8.0;
constexpr double kAsperityTableStep = 1.0 / 64.0;
constexpr int kAsperityTableNodes = 769;  // (max - min) / step + 1
}  // namespace

RingFilm::RingFilm(const FaceProfile& profile, const RingFilmParameters& p)
    : profile_(profile),
      p_(p),
      film_(profile,
            film_cell_faces(profile, {.cells = p.cells,
                                      .reference_film_m =
                                          p.grid_reference_roughness * p.asperity.sigma_m,
                                      .uniform_share = p.grid_uniform_share}),
            p.asperity.sigma_m) {
  validate(p_.asperity);
  if (!(p_.separation_time_s > 0.0) || !(p_.friction_velocity_m_s > 0.0) ||
      !(p_.max_separation_m > 0.0))
    throw std::invalid_argument(
        "RingFilm: separation_time_s, friction_velocity_m_s and max_separation_m must be > 0");
  shifted_.resize(film_.node_gap_m().size());
  asperity_table_.resize(kAsperityTableNodes);
}

FilmFlow RingFilm::flow(const RingFilmInputs& in) const {
  FilmFlow f;
  f.sliding_velocity_m_s = in.sliding_velocity_m_s;
  f.viscosity_Pa_s = in.viscosity_Pa_s;
  f.p_top_Pa = in.p_above_Pa;
  f.p_bottom_Pa = in.p_below_Pa;
  f.reference_split_z_m = profile_.contact_z_m;
  f.condition = p_.condition;
  f.supply_film_m = in.supply_film_m;
  return f;
}

// The asperity load of the current gap shifted by dh (a uniform change of h_min).
AsperityLoad RingFilm::asperity_shifted(double dh, bool derivative) {
  // No node closer than 8 sigma: nothing to carry (F_5/2(8) ~ 1e-17).
  if (film_.h_min_m() + dh >= 8.0 * p_.asperity.sigma_m) return {};
  const std::vector<double>& h = film_.node_nominal_gap_m();
  for (std::size_t k = 0; k < h.size(); ++k) shifted_[k] = h[k] + dh;
  return asperity_line_load(p_.asperity, film_.node_z_m().data(), shifted_.data(),
                            static_cast<int>(h.size()), derivative);
}

const RingFilm::AsperityNode& RingFilm::asperity_node(int j) {
  AsperityNode& n = asperity_table_[static_cast<std::size_t>(j)];
  if (n.generation == asperity_generation_) return n;
  const double sig = p_.asperity.sigma_m;
  const double h = sig * (kAsperityTableMin + kAsperityTableStep * j);
  const std::vector<double>& shape = film_.node_shape_m();
  for (std::size_t k = 0; k < shape.size(); ++k) shifted_[k] = h + shape[k];
  const AsperityLoad a = asperity_line_load(p_.asperity, film_.node_z_m().data(), shifted_.data(),
                                            static_cast<int>(shape.size()), true);
  n.load = a.load_N_per_m;
  n.moment = a.moment_N;
  n.dload = a.dload_dh_N_per_m2 * sig;
  n.dmoment = a.dmoment_dh_N_per_m * sig;
  n.generation = asperity_generation_;
  return n;
}

AsperityLoad RingFilm::asperity_now() {
  const double sig = p_.asperity.sigma_m, h = film_.h_min_m();
  if (h >= kAsperityTableMax * sig) return {};  // as asperity_shifted(0)
  const double x = h / sig;
  if (!(film_.twist_rad() == asperity_twist_)) {
    // A new twist: the exact load this time, the table (filled as needed) from the next call
    // of the same twist on.
    asperity_twist_ = film_.twist_rad();
    ++asperity_generation_;
    return asperity_shifted(0.0);
  }
  if (x < kAsperityTableMin) return asperity_shifted(0.0);
  const double u = (x - kAsperityTableMin) * (1.0 / kAsperityTableStep);
  const int i = std::min(static_cast<int>(u), kAsperityTableNodes - 2);
  const double t = u - i, t2 = t * t, t3 = t2 * t;
  const double h00 = 2 * t3 - 3 * t2 + 1, h10 = (t3 - 2 * t2 + t) * kAsperityTableStep,
               h01 = -2 * t3 + 3 * t2, h11 = (t3 - t2) * kAsperityTableStep;
  const AsperityNode& n0 = asperity_node(i);
  const AsperityNode& n1 = asperity_node(i + 1);
  AsperityLoad a;
  a.load_N_per_m = h00 * n0.load + h10 * n0.dload + h01 * n1.load + h11 * n1.dload;
  a.moment_N = h00 * n0.moment + h10 * n0.dmoment + h01 * n1.moment + h11 * n1.dmoment;
  if (!(a.load_N_per_m > 0.0)) return {};  // the interpolant's tail near 8 sigma
  return a;
}

RingFilmResult RingFilm::assemble(const RingFilmInputs& in, const FilmSolution& s,
                                  const AsperityLoad& a, double h) const {
  RingFilmResult r;
  const double U = in.sliding_velocity_m_s, z_min = film_.min_gap_z_m();
  r.h_min_m = h;
  r.dh_min_dt_m_s = s.squeeze_velocity_m_s;
  r.hydrodynamic_load_N_per_m = s.load_N_per_m;
  r.asperity_load_N_per_m = a.load_N_per_m;
  r.hydrodynamic_centre_z_m = s.load_centre_z_m(z_min);
  r.asperity_centre_z_m = a.load_N_per_m > 0.0 ? a.centre_z_m() : z_min;
  const double total = s.load_N_per_m + a.load_N_per_m;
  r.load_centre_z_m = std::abs(total) > 1e-9 ? (s.load_moment_N + a.moment_N) / total : z_min;
  r.hydrodynamic_friction_N_per_m = s.friction_N_per_m();
  r.boundary_friction_N_per_m =
      -p_.asperity.boundary_friction * a.load_N_per_m * std::tanh(U / p_.friction_velocity_m_s);
  r.pressure_axial_N_per_m = s.pressure_axial_N_per_m;
  r.wetted_width_m = s.wetted_width_m;
  r.rupture_z_m = s.rupture_z_m;
  r.inlet_z_m = s.inlet_z_m;
  r.min_gap_z_m = z_min;
  r.film_left_on_liner_m = U != 0.0 ? s.flux_out_m2_s / std::abs(U) : 0.0;
  r.starved = s.starved;
  r.iterations = s.iterations;
  return r;
}

namespace {
bool same_inputs(const RingFilmInputs& a, const RingFilmInputs& b) {
  return a.h_min_m == b.h_min_m && a.twist_rad == b.twist_rad &&
         a.sliding_velocity_m_s == b.sliding_velocity_m_s && a.p_above_Pa == b.p_above_Pa &&
         a.p_below_Pa == b.p_below_Pa && a.radial_load_N_per_m == b.radial_load_N_per_m &&
         a.viscosity_Pa_s == b.viscosity_Pa_s && a.supply_film_m == b.supply_film_m;
}
}  // namespace

RingFilmResult RingFilm::film_rates(const RingFilmInputs& in) {
  // The same inputs as one of the last two calls (a finite-difference Jacobian column of a
  // state this ring does not see, after one that it does): the same answer.
  for (int j = 0; j < have_; ++j) {
    const int i = (newest_ + 2 - j) % 2;
    if (same_inputs(in, last_in_[i])) return last_out_[i];
  }
  const double h = in.h_min_m, W = in.radial_load_N_per_m;
  if (!std::isfinite(h) || !std::isfinite(W))
    throw std::invalid_argument("film_rates: need a finite h_min and radial load");
  film_.set_gap(h, in.twist_rad);
  const AsperityLoad a = asperity_now();
  // W_film(V) - c max(V, 0) + A(h) = W, the separation damping c = (|W| + 1 N/m) tau / h_T.
  const double c =
      (std::abs(W) + 1.0) * p_.separation_time_s / film_.average_gap_of(h);
  const FilmSolution s = film_.solve_with_load(flow(in), W - a.load_N_per_m, c);
  RingFilmResult r = assemble(in, s, a, h);
  const double h_max = p_.max_separation_m;
  if (r.dh_min_dt_m_s > 0.0 && h > 0.5 * h_max) {  // the travel limit (see ring_film.hpp)
    const double x = std::min((h - 0.5 * h_max) / (0.5 * h_max), 1.0);
    const double keep = 1.0 - x * x * (3.0 - 2.0 * x);
    r.dh_min_dt_m_s = keep > 0.0 ? r.dh_min_dt_m_s * keep : 0.0;
    r.travel_limited = true;
  }
  r.separation_damping_N_per_m = -c * std::max(s.squeeze_velocity_m_s, 0.0);
  r.relaxed = std::abs(r.separation_damping_N_per_m) > 0.01 * (std::abs(W) + 1.0);
  last_h_ = h;
  newest_ = have_ == 0 ? 0 : 1 - newest_;
  have_ = std::min(have_ + 1, 2);
  last_in_[newest_] = in;
  last_out_[newest_] = r;
  return r;
}

RingFilmResult RingFilm::solve_quasi_static(const RingFilmInputs& in) {
  if (!std::isfinite(in.radial_load_N_per_m) || !std::isfinite(in.squeeze_velocity_m_s))
    throw std::invalid_argument("solve_ring_film: need a finite radial load and squeeze");
  const double sig = p_.asperity.sigma_m, W = in.radial_load_N_per_m;
  const FilmFlow f = flow(in);
  have_ = 0;  // film_() is moved below
  RingFilmResult best;
  int its = 0;
  // Residual of the balance at x = asinh(h / sigma) (log-like for h >> sigma, and through
  // h <= 0 where the asperities carry the load): decreasing in h.
  const auto residual = [&](double x) {
    const double h = sig * std::sinh(x);
    film_.set_gap(h, in.twist_rad);
    const AsperityLoad a = asperity_now();
    const FilmSolution s = film_.solve_with_squeeze(f, in.squeeze_velocity_m_s);
    best = assemble(in, s, a, h);
    its += s.iterations;
    return s.load_N_per_m + a.load_N_per_m - W;
  };
  const double x_lo = std::asinh(-3.0), x_hi = std::asinh(1e4);
  const double guess = in.h_min_m != 0.0 ? in.h_min_m : last_h_ != 0.0 ? last_h_ : 3.0 * sig;
  double xa = std::clamp(std::asinh(guess / sig), x_lo, x_hi), fa = residual(xa);
  // Bracket: step toward the root (f > 0: the film carries too much, thicken it).
  const double dir = fa > 0.0 ? 1.0 : -1.0;
  double xb = xa, fb = fa, step = 0.25;
  while ((fb > 0.0) == (fa > 0.0) && fb != 0.0) {
    xa = xb;
    fa = fb;
    if ((dir > 0 && xb >= x_hi) || (dir < 0 && xb <= x_lo)) {
      best.no_equilibrium = true;
      best.iterations = its;
      last_h_ = best.h_min_m;
      return best;
    }
    xb = std::clamp(xb + dir * step, x_lo, x_hi);
    fb = residual(xb);
    step *= 2.0;
  }
  // Illinois regula falsi on [xa, xb] (the end kept twice has its residual halved).
  const double tol_f = 1e-10 * std::max(std::abs(W), 1.0);
  double fc = fb;
  for (int it = 0; it < 100 && std::abs(fc) > tol_f && std::abs(xb - xa) > 1e-13; ++it) {
    const double xc = (xa * fb - xb * fa) / (fb - fa);
    fc = residual(xc);
    if ((fc > 0.0) != (fb > 0.0)) {
      xa = xb;
      fa = fb;
    } else {
      fa *= 0.5;
    }
    xb = xc;
    fb = fc;
  }
  best.dh_min_dt_m_s = in.squeeze_velocity_m_s;
  best.iterations = its;
  last_h_ = best.h_min_m;
  return best;
}

RingFilmResult film_rates(RingFilm& film, const RingFilmInputs& in) {
  return film.film_rates(in);
}

RingFilmResult solve_ring_film(RingFilm& film, const RingFilmInputs& in) {
  return film.solve_quasi_static(in);
}

}  // namespace ringtwist::ringgas::lube
