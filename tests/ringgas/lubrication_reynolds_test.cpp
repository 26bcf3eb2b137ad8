// The finite-volume Reynolds film (ringgas/lubrication/reynolds_film.hpp) against closed forms:
// the parabolic (barrel) slider under Half-Sommerfeld and Reynolds conditions, the flat tilted
// pad, the pure squeeze of a parabola; each with its observed order of convergence.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <vector>

#include "ringgas/lubrication/film_grid.hpp"
#include "ringgas/lubrication/reynolds_film.hpp"

namespace ringtwist::ringgas::lube {
namespace {

// The shipped top ring's barrel: 1.5 mm face, apex at mid-height, 8 um drop at the edges.
constexpr double kB = 1.5e-3, kX = 0.5 * kB, kDrop = 8e-6;
constexpr double kR = kX * kX / (2.0 * kDrop);  // 35.2 mm
constexpr double kMu = 0.01, kU = 10.0;         // 10 mPa s, ring moving up at 10 m/s
// Profile knots: the chords' error (B / 65536)^2 / (8 R) = 2e-15 m stays below the solver's
// error at 320 cells (the default 4097 knots leave 5e-13 m: 1e-6 of a 0.5 um film).
constexpr int kKnots = 65537;

// Closed forms for h = h0 + x^2 / (2R), x = z - B/2 = a tan(gamma), a = sqrt(2 R h0):
//   J_n(x) = integral_0^x dx/h^n = (a / h0^n) integral_0^gamma cos^(2n-2)
struct Parabola {
  double h0, a;
  explicit Parabola(double h0_) : h0(h0_), a(std::sqrt(2.0 * kR * h0_)) {}
  [[nodiscard]] double h(double x) const { return h0 + x * x / (2.0 * kR); }
  [[nodiscard]] double J(int n, double x) const {
    const double g = std::atan(x / a);
    switch (n) {
      case 1:
        return a / h0 * g;
      case 2:
        return a / (h0 * h0) * (0.5 * g + 0.25 * std::sin(2 * g));
      default:
        return a / (h0 * h0 * h0) *
               (3.0 / 8.0 * g + 0.25 * std::sin(2 * g) + std::sin(4 * g) / 32.0);
    }
  }
  // integral_{x1}^{x2} J_n dx (by parts: x J_n - integral x / h^n, the latter R [h^(1-n)/(1-n)]).
  [[nodiscard]] double intJ(int n, double x1, double x2) const {
    const double by_parts = x2 * J(n, x2) - x1 * J(n, x1);
    const double xh = n == 2 ? kR * (1.0 / h(x1) - 1.0 / h(x2))
                             : 0.5 * kR * (1.0 / (h(x1) * h(x1)) - 1.0 / (h(x2) * h(x2)));
    return by_parts - xh;
  }
};

struct Reference {
  double load, friction;
};

// Half-Sommerfeld: the Sommerfeld pressure -6 mu U (J2 - h* J3), h* = J2(X)/J3(X), is odd in x
// and positive for x > 0 (the converging, leading half for U > 0); the lower half cavitates
// from x = 0, where h_c = h0 (streamers of fraction h0/h).
Reference half_sommerfeld(double h0) {
  const Parabola P(h0);
  const double hs = P.J(2, kX) / P.J(3, kX);
  const double load = -6.0 * kMu * kU * (P.intJ(2, 0.0, kX) - hs * P.intJ(3, 0.0, kX));
  const double couette = -kMu * kU * (P.J(1, kX) + h0 * P.J(2, kX));
  const double poiseuille = 3.0 * kMu * kU * (P.J(1, kX) - hs * P.J(2, kX));
  return {load, couette + poiseuille};
}

// Reynolds: the film from x = X down to x_c < 0 with p(x_c) = 0 = p'(x_c), so h* = h(x_c):
//   (J2(x_c) - J2(X)) - h(x_c) (J3(x_c) - J3(X)) = 0, solved by bisection to round-off.
Reference reynolds(double h0, double* x_c_out = nullptr) {
  const Parabola P(h0);
  const auto F = [&](double x) {
    return (P.J(2, x) - P.J(2, kX)) - P.h(x) * (P.J(3, x) - P.J(3, kX));
  };
  // F(-X) = 2 integral (h_X - h)/h^3 > 0 > F(0) = integral (h0 - h)/h^3 (over [0, X]).
  double lo = -kX, hi = 0.0;
  EXPECT_GT(F(lo), 0.0);
  EXPECT_LT(F(hi), 0.0);
  for (int k = 0; k < 200; ++k) {
    const double mid = 0.5 * (lo + hi);
    (F(mid) > 0.0 ? lo : hi) = mid;
  }
  const double xc = 0.5 * (lo + hi), hc = P.h(xc);
  const double load = -6.0 * kMu * kU *
                      (P.intJ(2, xc, kX) - P.J(2, kX) * (kX - xc) -
                       hc * (P.intJ(3, xc, kX) - P.J(3, kX) * (kX - xc)));
  const double couette = -kMu * kU * (P.J(1, kX) - P.J(1, xc) + hc * (P.J(2, xc) - P.J(2, -kX)));
  const double poiseuille =
      3.0 * kMu * kU * (P.J(1, kX) - P.J(1, xc) - hc * (P.J(2, kX) - P.J(2, xc)));
  if (x_c_out) *x_c_out = xc;
  return {load, couette + poiseuille};
}

FilmFlow sliding(CavitationCondition c, double U = kU) {
  FilmFlow f;
  f.sliding_velocity_m_s = U;
  f.viscosity_Pa_s = kMu;
  f.condition = c;
  f.reference_split_z_m = kX;
  return f;
}

// Errors at N = 20, 40, ..., 320 cells of a quantity against its reference, and the observed
// orders. Even N put the barrel's apex on a cell face in every grid (with odd N it sits at a
// centre and the Half-Sommerfeld kink there costs an extra half-cell error: the sequence is then
// second order only from N = 50 on).
struct Convergence {
  std::vector<double> rel_error, order;
};
Convergence converge(const std::function<double(int)>& value, double reference) {
  Convergence c;
  for (int n = 20; n <= 320; n *= 2) c.rel_error.push_back(std::abs(value(n) / reference - 1.0));
  for (std::size_t k = 0; k + 1 < c.rel_error.size(); ++k)
    c.order.push_back(std::log2(c.rel_error[k] / c.rel_error[k + 1]));
  return c;
}

// Least-squares slope of log(error) against log(N), negated.
double fitted_order(const Convergence& c) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double m = static_cast<double>(c.rel_error.size());
  for (std::size_t k = 0; k < c.rel_error.size(); ++k) {
    const double x = std::log(20.0 * std::pow(2.0, static_cast<double>(k)));
    const double y = std::log(c.rel_error[k]);
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
  }
  return -(m * sxy - sx * sy) / (m * sxx - sx * sx);
}

void print(const char* what, const Convergence& c) {
  std::printf("%-28s", what);
  for (double e : c.rel_error) std::printf(" %9.2e", e);
  std::printf("   orders");
  for (double o : c.order) std::printf(" %5.2f", o);
  std::printf("   fitted %.2f\n", fitted_order(c));
}

// Second order: every observed order between 1.8 and 2.2 (the free boundary of the Reynolds
// condition crossing cells adds some scatter), and the error at N = 80 cells (the default)
// below `at_80` (the measured error constant, rounded up).
void expect_second_order(const Convergence& c, double at_80, double order_lo = 1.8,
                         double order_hi = 2.2, std::size_t first_pair = 0) {
  for (std::size_t k = first_pair; k < c.order.size(); ++k) {
    const double o = c.order[k];
    EXPECT_GT(o, order_lo);
    EXPECT_LT(o, order_hi);
  }
  EXPECT_LT(c.rel_error[2], at_80);  // N = 80
}

// Where the Reynolds condition's free boundary crosses the cells, the error's constant depends
// on where in its cell the rupture falls: the error stays under a second-order envelope,
// e(N) <= e_80 (80 / N)^2 at every N, and the least-squares order is about 2.
void expect_second_order_envelope(const Convergence& c, double at_80) {
  for (std::size_t k = 0; k < c.rel_error.size(); ++k) {
    const double n = 20.0 * std::pow(2.0, static_cast<double>(k));
    EXPECT_LT(c.rel_error[k], at_80 * (80.0 / n) * (80.0 / n)) << "N = " << n;
  }
  EXPECT_GT(fitted_order(c), 1.7);
  EXPECT_LT(fitted_order(c), 2.6);
}

double solve_load(FaceProfile face, int n, double h0, double twist, const FilmFlow& f,
                  double V = 0.0, double* friction = nullptr, double* centre = nullptr) {
  ReynoldsFilm film(face, n);
  film.set_gap(h0, twist);
  const FilmSolution s = film.solve_with_squeeze(f, V);
  if (friction) *friction = s.friction_N_per_m();
  if (centre) *centre = s.load_centre_z_m(0.0);
  return s.load_N_per_m;
}

TEST(ParabolicSlider, HalfSommerfeldLoadAndFrictionConvergeAtSecondOrder) {
  const FaceProfile face = parabolic_face(kB, kX, kR, kKnots);
  for (double h0 : {1e-6, 4e-6}) {
    const Reference ref = half_sommerfeld(h0);
    const FilmFlow f = sliding(CavitationCondition::HalfSommerfeld);
    const Convergence load =
        converge([&](int n) { return solve_load(face, n, h0, 0.0, f); }, ref.load);
    const Convergence fr = converge(
        [&](int n) {
          double F;
          solve_load(face, n, h0, 0.0, f, 0.0, &F);
          return F;
        },
        ref.friction);
    std::printf("h0 = %.0f um: HS load %.4f N/m, friction %.4f N/m\n", h0 * 1e6, ref.load,
                ref.friction);
    print("  load", load);
    print("  friction", fr);
    expect_second_order(load, 2e-3);
    expect_second_order(fr, 5e-4);
  }
}

// The graded grid (film_grid.hpp, h_ref = h0, half the cells even; finest cells around the
// apex) keeps the second order: Half-Sommerfeld load and friction against the closed form,
// every observed order in [1.8, 2.2].
TEST(ParabolicSlider, GradedGridKeepsSecondOrder) {
  const FaceProfile face = parabolic_face(kB, kX, kR, kKnots);
  const double h0 = 1e-6;
  const Reference ref = half_sommerfeld(h0);
  const FilmFlow f = sliding(CavitationCondition::HalfSommerfeld);
  const auto solve = [&](int n) {
    ReynoldsFilm film(face, film_cell_faces(face, {.cells = n, .reference_film_m = h0}), 0.0);
    film.set_gap(h0, 0.0);
    return film.solve_with_squeeze(f, 0.0);
  };
  const Convergence load = converge([&](int n) { return solve(n).load_N_per_m; }, ref.load);
  const Convergence fr =
      converge([&](int n) { return solve(n).friction_N_per_m(); }, ref.friction);
  print("  graded load", load);
  print("  graded friction", fr);
  expect_second_order(load, 2e-3);
  expect_second_order(fr, 1e-3);
}

TEST(ParabolicSlider, ReynoldsLoadAndFrictionConvergeAtSecondOrder) {
  const FaceProfile face = parabolic_face(kB, kX, kR, kKnots);
  for (double h0 : {1e-6, 4e-6}) {
    double xc;
    const Reference ref = reynolds(h0, &xc);
    const FilmFlow f = sliding(CavitationCondition::Reynolds);
    const Convergence load =
        converge([&](int n) { return solve_load(face, n, h0, 0.0, f); }, ref.load);
    const Convergence fr = converge(
        [&](int n) {
          double F;
          solve_load(face, n, h0, 0.0, f, 0.0, &F);
          return F;
        },
        ref.friction);
    std::printf("h0 = %.0f um: Reynolds load %.4f N/m, friction %.4f N/m, x_c/a = %.4f\n", h0 * 1e6,
                ref.load, ref.friction, xc / std::sqrt(2 * kR * h0));
    print("  load", load);
    print("  friction", fr);
    expect_second_order_envelope(load, 1e-3);
    expect_second_order_envelope(fr, 1e-3);
    // The film's end: the rupture lies within a cell of x_c.
    ReynoldsFilm film(face, 200);
    film.set_gap(h0, 0.0);
    const FilmSolution s = film.solve_with_squeeze(f, 0.0);
    EXPECT_NEAR(s.rupture_z_m, kX + xc, film.cell_width_m());
    EXPECT_NEAR(s.wetted_width_m, kX - xc, film.cell_width_m());
    // The oil left on the liner is half the gap at the rupture (Couette flux U h_c / 2).
    EXPECT_NEAR(s.flux_out_m2_s / kU, 0.5 * Parabola(h0).h(xc), 1e-3 * Parabola(h0).h(xc));
  }
}

// The wide-face limit of the Reynolds-condition cylinder (Martin 1916; Hamrock, "Fundamentals
// of Fluid Film Lubrication", Ch. 8): W = 2.45 mu U R / h0 per unit length (one surface
// moving at U), the rupture at x_c = -0.475 a. Our face is finite: X / a = 1.0 at h0 = 2 um,
// 28 at h0 = 0.01 um, where the pressure cut beyond the face's edge (~ (a / X)^2) is < 1 %.
TEST(ParabolicSlider, ReynoldsApproachesMartinsCylinderForAWideFace) {
  const double h0 = 0.01e-6;
  double xc;
  const Reference ref = reynolds(h0, &xc);
  const double a = std::sqrt(2 * kR * h0);
  std::printf("X/a = %.1f: x_c/a = %.4f, W h0/(mu U R) = %.4f\n", kX / a, xc / a,
              ref.load / (kMu * kU * kR / h0));
  EXPECT_NEAR(xc / a, -0.475, 0.005);
  EXPECT_NEAR(ref.load / (kMu * kU * kR / h0), 2.45, 0.025);
  // The solver at a film ratio X / a = 6.3 (h0 = 0.05 um; a = 8 cells of 320).
  const double h1 = 0.05e-6;
  const double fv = solve_load(parabolic_face(kB, kX, kR, kKnots), 320, h1, 0.0,
                               sliding(CavitationCondition::Reynolds));
  EXPECT_NEAR(fv / reynolds(h1).load, 1.0, 2e-3);
}

// Reversing the sliding mirrors the film: the same load, the opposite friction.
TEST(ParabolicSlider, ReversalMirrorsTheFilm) {
  const FaceProfile face = parabolic_face(kB, kX, kR, kKnots);
  ReynoldsFilm film(face, 80);
  film.set_gap(2e-6, 0.0);
  const FilmSolution up = film.solve_with_squeeze(sliding(CavitationCondition::Reynolds), 0.0);
  const FilmSolution down =
      film.solve_with_squeeze(sliding(CavitationCondition::Reynolds, -kU), 0.0);
  EXPECT_NEAR(down.load_N_per_m / up.load_N_per_m, 1.0, 1e-12);
  EXPECT_NEAR(down.friction_N_per_m() / up.friction_N_per_m(), -1.0, 1e-12);
  EXPECT_LT(up.friction_N_per_m(), 0.0);  // opposes the ring's motion
  EXPECT_NEAR(down.load_centre_z_m(0) - kX, -(up.load_centre_z_m(0) - kX), 1e-12);
  EXPECT_GT(up.load_centre_z_m(0), kX);  // the pressure builds on the leading (upper) half
}

// Flat tilted pad: a flat face twisted by phi > 0 (recess phi z, the film thinnest at the
// bottom edge) sliding up: inlet film h_i = h_o + phi B at the top, outlet h_o at the bottom,
// full film. p = (6 mu U / phi) [1/h - h*/(2h^2) - 1/h_o + h*/(2 h_o^2)], h* = 2 h_i h_o/(h_i +
// h_o).
TEST(TiltedPad, LoadCentreOfPressureAndFrictionConvergeAtSecondOrder) {
  const double ho = 2e-6, phi = 4e-6 / kB;  // m = h_i / h_o = 3
  const double hi = ho + phi * kB, m = hi / ho, hs = 2 * hi * ho / (hi + ho);
  const double C = 1.0 / ho - hs / (2 * ho * ho), k = 6 * kMu * kU / phi;
  const double load = k / phi * (std::log(m) - 0.5 * hs * (1 / ho - 1 / hi) - C * (hi - ho));
  // The classical form of the fixed-incline slider (Hamrock, "Fundamentals of Fluid Film
  // Lubrication", Ch. 8), the moving surface at U.
  const double classical = 6 * kMu * kU * kB * kB / (ho * ho * (m - 1) * (m - 1)) *
                           (std::log(m) - 2 * (m - 1) / (m + 1));
  ASSERT_NEAR(load / classical, 1.0, 1e-12);
  // integral z p dz with z = (h - h_o) / phi.
  const double I1 = (hi - ho) - ho * std::log(m);   // integral (h - h_o)/h dh
  const double I2 = std::log(m) - (1.0 - 1.0 / m);  // integral (h - h_o)/h^2 dh
  const double I0 = 0.5 * (hi - ho) * (hi - ho);    // integral (h - h_o) dh
  const double moment = k / (phi * phi) * (I1 - 0.5 * hs * I2 - C * I0);
  const double centre = moment / load;
  const double friction =
      -kMu * kU / phi * std::log(m) + 3 * kMu * kU / phi * (std::log(m) - hs * (1 / ho - 1 / hi));
  std::printf("tilted pad m = 3: W = %.4f N/m, centre %.4f mm above the outlet, F = %.4f N/m\n",
              load, centre * 1e3, friction);
  const FaceProfile face = flat_face(kB);
  const FilmFlow f = sliding(CavitationCondition::Reynolds);
  const Convergence cl = converge([&](int n) { return solve_load(face, n, ho, phi, f); }, load);
  const Convergence cc = converge(
      [&](int n) {
        double z;
        solve_load(face, n, ho, phi, f, 0.0, nullptr, &z);
        return z;
      },
      centre);
  const Convergence cf = converge(
      [&](int n) {
        double F;
        solve_load(face, n, ho, phi, f, 0.0, &F);
        return F;
      },
      friction);
  print("  load", cl);
  print("  centre of pressure", cc);
  print("  friction", cf);
  expect_second_order(cl, 1e-3);
  expect_second_order(cc, 1e-3);
  expect_second_order(cf, 1e-3);
  // The classical centre of pressure lies downstream of the middle (toward the outlet).
  EXPECT_LT(centre, 0.5 * kB);
  // Half-Sommerfeld and Reynolds agree for a converging film (nothing cavitates).
  EXPECT_NEAR(solve_load(face, 80, ho, phi, sliding(CavitationCondition::HalfSommerfeld)) /
                  solve_load(face, 80, ho, phi, f),
              1.0, 1e-12);
}

// Pure squeeze of the parabola (U = 0, dh/dt = V < 0): p = -6 mu V R (1/h^2 - 1/h_e^2),
// W = -12 mu V R (J2(X) - X / h_e^2); its wide-face limit is 3 sqrt(2) pi mu |V| R^1.5 / h0^1.5.
TEST(Squeeze, ParabolaLoadConvergesAtSecondOrder) {
  const FaceProfile face = parabolic_face(kB, kX, kR, kKnots);
  const double V = -1e-3;
  for (double h0 : {0.5e-6, 2e-6}) {
    const Parabola P(h0);
    const double he = P.h(kX);
    const double load = -12 * kMu * V * kR * (P.J(2, kX) - kX / (he * he));
    const FilmFlow f = sliding(CavitationCondition::Reynolds, 0.0);
    const Convergence c = converge([&](int n) { return solve_load(face, n, h0, 0.0, f, V); }, load);
    std::printf("squeeze h0 = %.1f um: W = %.3f N/m (wide-face limit %.3f)\n", h0 * 1e6, load,
                3 * std::sqrt(2.0) * std::numbers::pi * kMu * -V * std::pow(kR / h0, 1.5));
    print("  load", c);
    expect_second_order(c, 1e-3, 1.8, 2.2, 1);  // N = 20 is pre-asymptotic at 0.5 um
  }
  // The solve for a given load returns the squeeze velocity that carries it.
  ReynoldsFilm film(face, 80);
  film.set_gap(1e-6, 0.0);
  const FilmSolution s = film.solve_with_squeeze(sliding(CavitationCondition::Reynolds, 0.0), V);
  const FilmSolution back =
      film.solve_with_load(sliding(CavitationCondition::Reynolds, 0.0), s.load_N_per_m);
  EXPECT_NEAR(back.squeeze_velocity_m_s / V, 1.0, 1e-10);
  // A separating squeeze cavitates (p >= 0) and carries a negative load.
  const FilmSolution sep = film.solve_with_squeeze(sliding(CavitationCondition::Reynolds, 0.0), -V);
  EXPECT_LE(sep.load_N_per_m, 0.0);
  for (double p : film.pressure_Pa()) EXPECT_GE(p, -1e-9);
}

// A flat face in any state of asperity contact: the gap is the same everywhere, so the film
// passes the Couette flux unchanged and the discrete pressure is exactly the straight line
// between the edge pressures (the edge faces are half a cell out), whatever the gap's size.
// Deep in contact (h_min = -4 sigma: h_T = 7e-6 sigma) the conductances are 3e-16 of a
// 1 um film's; a solve that forms the pressures from the Couette flux u_m h itself rather
// than from its differences lost them to round-off (8 Pa of 2e5 at -3 sigma, no convergence
// at -4 sigma), the rows' Thomas algorithm did not.
TEST(FlatFace, PressureIsTheEdgePressuresLineAtAnyContact) {
  const double sigma = 0.3e-6, B = 1.5e-3;
  const FaceProfile face = flat_face(B);
  for (int cells : {24, 33}) {
    ReynoldsFilm film(face, uniform_cell_faces(face, cells), sigma);
    for (double lambda : {3.0, 0.0, -2.0, -3.0, -4.0}) {
      film.set_gap(lambda * sigma, 0.0);
      for (CavitationCondition c : {CavitationCondition::Reynolds,
                                    CavitationCondition::HalfSommerfeld}) {
        FilmFlow f;
        f.sliding_velocity_m_s = -8.0;
        f.viscosity_Pa_s = 0.008;
        f.p_bottom_Pa = 3e5;
        f.p_top_Pa = 1e5;
        f.reference_split_z_m = 0.6e-3;
        f.condition = c;
        const FilmSolution s = film.solve_with_squeeze(f, 0.0);
        double worst = 0.0;
        for (int i = 0; i < cells; ++i) {
          const double line = f.p_bottom_Pa + (f.p_top_Pa - f.p_bottom_Pa) *
                                                  (film.cell_centre_z_m()[i] - face.bottom_z_m()) / B;
          worst = std::max(worst, std::abs(film.pressure_Pa()[i] - line));
        }
        // Round-off of a sum over the cells: ~1e-16 of the pressures x the cells.
        EXPECT_LT(worst, 1e-11 * f.p_bottom_Pa) << cells << " cells, h_min " << lambda << " sigma";
        // The line's load relative to the face-load model's split at z = 0.6 mm:
        // W = integral (p - p_ref) dz of a line from 3e5 to 1e5 Pa.
        const double W = 0.5 * (f.p_bottom_Pa + f.p_top_Pa) * B -
                         (f.p_bottom_Pa * 0.6e-3 + f.p_top_Pa * (B - 0.6e-3));
        EXPECT_NEAR(s.load_N_per_m, W, 1e-9 * f.p_bottom_Pa * B);
      }
    }
  }
}

// Twist tilts the film: a flat face twisted by phi > 0 (outer edge lifted) stands off the bore
// by phi z at height z above its lower edge; a taper twisted by more than its angle in the
// other sense touches with its upper edge.
TEST(FaceProfile, TwistTiltsTheFilm) {
  ReynoldsFilm flat(flat_face(1.5e-3), 10);
  flat.set_gap(1e-6, 2e-3);
  EXPECT_NEAR(flat.min_gap_z_m(), 0.0, 1e-15);
  EXPECT_NEAR(flat.node_gap_m().back(), 1e-6 + 2e-3 * 1.5e-3, 1e-15);
  const double t = std::tan(std::numbers::pi / 180.0);
  ReynoldsFilm taper(taper_face(1.5e-3, std::numbers::pi / 180.0), 10);
  taper.set_gap(1e-6, -2.0 * t);
  EXPECT_NEAR(taper.min_gap_z_m(), 1.5e-3, 1e-15);
  EXPECT_NEAR(taper.node_gap_m().front(), 1e-6 + t * 1.5e-3, 1e-15);
  // The barrel's minimum moves off the apex by phi R (the parabola's vertex), found exactly.
  const double R = 0.035;
  ReynoldsFilm barrel(parabolic_face(1.5e-3, 0.75e-3, R), 10);
  barrel.set_gap(1e-6, 5e-3);
  EXPECT_NEAR(barrel.min_gap_z_m(), 0.75e-3 - 5e-3 * R, 1e-9);
}

}  // namespace
}  // namespace ringtwist::ringgas::lube
