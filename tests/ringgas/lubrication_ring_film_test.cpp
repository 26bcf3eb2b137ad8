// Mixed lubrication of a ring face (ringgas/lubrication/ring_film.hpp): the radial balance,
// the state's rest point, Stribeck behaviour, the film's scaling with mu U, the taper that
// builds no film toward its contact edge, the starved inlet's mass balance, the separation
// damping.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "mesh/cross_section.hpp"
#include "ringgas/lubrication/ring_film.hpp"
#include "tests/mesh/test_rings.hpp"

namespace ringtwist::ringgas::lube {
namespace {

constexpr double kDrop = 8e-6, kB = 1.5e-3, kX = 0.75e-3, kR = kX * kX / (2 * kDrop);

RingFilmParameters parameters(double sigma = 0.36e-6, int cells = 40) {
  RingFilmParameters p;
  p.cells = cells;
  p.asperity.sigma_m = sigma;
  p.asperity.contact_modulus_Pa = contact_modulus_Pa(160e9, 0.28, 115e9, 0.26);
  return p;
}

RingFilmInputs inputs(double U, double mu, double W = 300.0) {
  RingFilmInputs in;
  in.sliding_velocity_m_s = U;
  in.viscosity_Pa_s = mu;
  in.radial_load_N_per_m = W;
  return in;
}

FaceProfile shipped_barrel() {
  return face_profile(mesh::make_cross_section(test::top_ring().section));
}
FaceProfile shipped_taper() {
  return face_profile(mesh::make_cross_section(test::second_ring().section));
}

// The quasi-static film carries W; it is the rest point of the state's rate: thicker films
// thin, thinner ones thicken; the rate balances the load with the squeeze it implies.
TEST(RingFilm, QuasiStaticFilmIsTheRestPointOfTheState) {
  RingFilm film(shipped_barrel(), parameters());
  for (double U : {0.5, 5.0, -5.0}) {
    const RingFilmInputs in = inputs(U, 0.008);
    const RingFilmResult q = solve_ring_film(film, in);
    EXPECT_FALSE(q.no_equilibrium);
    EXPECT_NEAR(q.hydrodynamic_load_N_per_m + q.asperity_load_N_per_m, 300.0, 3e-8);
    RingFilmInputs s = in;
    s.h_min_m = q.h_min_m;
    const RingFilmResult r = film_rates(film, s);
    // At the rest point the squeeze carries the residual of the quasi-static solve (< 3e-8 N/m
    // against a squeeze stiffness > 1e5 N s/m^2): |dh/dt| < 1e-12 m/s.
    EXPECT_LT(std::abs(r.dh_min_dt_m_s), 1e-12) << "U = " << U;
    // The same inputs again: the cached answer, identical.
    EXPECT_EQ(film_rates(film, s).dh_min_dt_m_s, r.dh_min_dt_m_s);
    s.h_min_m = 1.02 * q.h_min_m;
    EXPECT_LT(film_rates(film, s).dh_min_dt_m_s, 0.0);
    s.h_min_m = 0.98 * q.h_min_m;
    const RingFilmResult thin = film_rates(film, s);
    EXPECT_GT(thin.dh_min_dt_m_s, 0.0);
    // The rate closes the balance (the separation damping included).
    EXPECT_NEAR(thin.hydrodynamic_load_N_per_m + thin.asperity_load_N_per_m +
                    thin.separation_damping_N_per_m,
                300.0, 1e-8);
    // The film's pressure builds on the leading side: above the apex when moving up.
    EXPECT_GT((q.hydrodynamic_centre_z_m - 0.75e-3) * U, 0.0);
    EXPECT_LT(q.friction_N_per_m() * U, 0.0);  // friction opposes the sliding
  }
}

// The travel limit (ring_film.hpp): a ring whose radial load has vanished (W < 0) leaves the
// liner; its separating rate is the free film's up to half the travel, falls smoothly (with
// its slope) to 0 at the travel and stays 0 beyond; an approaching rate is never touched.
TEST(RingFilm, SeparationStopsAtTheRingsTravel) {
  const double h_max = 20e-6;
  RingFilmParameters limited = parameters();
  limited.max_separation_m = h_max;
  RingFilm free(shipped_barrel(), parameters()), film(shipped_barrel(), limited);
  const auto rate = [](RingFilm& f, double h, double W) {
    RingFilmInputs in = inputs(5.0, 0.008, W);
    in.h_min_m = h;
    return film_rates(f, in);
  };
  for (double h : {2e-6, 6e-6, 10e-6}) {
    const RingFilmResult a = rate(free, h, -10.0), b = rate(film, h, -10.0);
    EXPECT_GT(a.dh_min_dt_m_s, 0.0);
    EXPECT_EQ(b.dh_min_dt_m_s, a.dh_min_dt_m_s) << h;
    EXPECT_FALSE(b.travel_limited);
  }
  // x = (h - h_max / 2) / (h_max / 2): the kept share 1 - 3 x^2 + 2 x^3.
  for (double x : {0.25, 0.5, 0.75}) {
    const double h = 0.5 * h_max * (1.0 + x);
    const RingFilmResult a = rate(free, h, -10.0), b = rate(film, h, -10.0);
    EXPECT_NEAR(b.dh_min_dt_m_s / a.dh_min_dt_m_s, 1.0 - x * x * (3.0 - 2.0 * x), 1e-12) << x;
    EXPECT_TRUE(b.travel_limited);
  }
  for (double h : {h_max, 2.0 * h_max, 1e-3}) EXPECT_EQ(rate(film, h, -10.0).dh_min_dt_m_s, 0.0);
  // Approaching (a load the film at 15 um cannot carry): the free film's rate.
  EXPECT_LT(rate(film, 15e-6, 300.0).dh_min_dt_m_s, 0.0);
  EXPECT_EQ(rate(film, 15e-6, 300.0).dh_min_dt_m_s, rate(free, 15e-6, 300.0).dh_min_dt_m_s);
  RingFilmParameters bad = parameters();
  bad.max_separation_m = 0.0;
  EXPECT_THROW(RingFilm(shipped_barrel(), bad), std::invalid_argument);
}

// Stribeck: at a fixed load and speed, the friction coefficient f = |F| / W against the
// Hersey number mu U / W starts at the boundary coefficient (asperities carry all), falls
// through mixed lubrication and rises again once the film carries the load (viscous shear
// ~ mu U / h with h ~ (mu U)^(1/2) near h ~ drop).
TEST(RingFilm, StribeckCurveFallsThenRises) {
  RingFilm film(shipped_barrel(), parameters());
  std::vector<double> hersey, f, ratio;
  for (double mu = 1e-6; mu < 2.0; mu *= 1.6) {
    const RingFilmResult r = solve_ring_film(film, inputs(5.0, mu));
    hersey.push_back(mu * 5.0 / 300.0);
    f.push_back(std::abs(r.friction_N_per_m()) / 300.0);
    ratio.push_back(r.h_min_m / 0.36e-6);
  }
  std::size_t k_min = 0;
  for (std::size_t k = 1; k < f.size(); ++k)
    if (f[k] < f[k_min]) k_min = k;
  std::printf(
      "f = %.4f at Hersey %.1e (h/sigma %.2f); minimum %.4f at %.1e (h/sigma %.2f); "
      "%.4f at %.1e (h/sigma %.1f)\n",
      f.front(), hersey.front(), ratio.front(), f[k_min], hersey[k_min], ratio[k_min], f.back(),
      hersey.back(), ratio.back());
  EXPECT_NEAR(f.front(), 0.1, 0.002);  // boundary: f_b (the film carries < 2 %)
  EXPECT_GT(k_min, 2u);
  EXPECT_LT(k_min, f.size() - 3);
  for (std::size_t k = 1; k <= k_min; ++k) EXPECT_LT(f[k], f[k - 1]) << "k = " << k;
  for (std::size_t k = k_min + 1; k < f.size(); ++k) EXPECT_GT(f[k], f[k - 1]) << "k = " << k;
  // The minimum lies at the end of mixed lubrication, a film ratio of a few.
  EXPECT_GT(ratio[k_min], 1.5);
  EXPECT_LT(ratio[k_min], 6.0);
  EXPECT_LT(f[k_min], 0.02);
}

// h_min against mu U for the parabolic face in the hydrodynamic regime (sigma = 0.05 um: no
// contact above 0.5 um). W = mu U B^2 / h^2 g(h / drop): the local exponent d ln h / d ln(mu U)
// is 1/2 where g is flat, at h ~ drop (the ring's regime); it tends to 1 for h << drop
// (Martin's cylinder, W ~ mu U R / h) and to 1/3 for h >> drop (a nearly flat face,
// W ~ mu U drop B^2 / h^3).
TEST(RingFilm, FilmScalesWithTheSquareRootOfMuUWhereItIsAsThickAsTheDrop) {
  RingFilm film(parabolic_face(kB, kX, kR), parameters(0.05e-6, 160));
  std::vector<double> h, mu_u;
  for (double mu = 4e-4; mu < 1e4; mu *= 1.25) {
    h.push_back(solve_ring_film(film, inputs(1.0, mu)).h_min_m / kDrop);
    mu_u.push_back(mu);
  }
  const auto exponent = [&](std::size_t k) {
    return std::log(h[k + 1] / h[k]) / std::log(mu_u[k + 1] / mu_u[k]);
  };
  double at_half = 0.0, low = 0.0, high = 0.0;
  for (std::size_t k = 0; k + 1 < h.size(); ++k) {
    if (exponent(k) >= 0.5 && exponent(k + 1) < 0.5) at_half = std::sqrt(h[k] * h[k + 1]);
    if (h[k] > 0.02 && h[k] < 0.05) low = std::max(low, exponent(k));
    if (h[k] > 40.0) high = exponent(k);
  }
  std::printf("exponent 1/2 at h/drop = %.2f; %.3f at h/drop ~ 0.03; %.3f at h/drop > 40\n",
              at_half, low, high);
  EXPECT_GT(at_half, 0.6);
  EXPECT_LT(at_half, 1.4);
  EXPECT_GT(low, 0.9);
  EXPECT_NEAR(high, 1.0 / 3.0, 0.01);
}

// The shipped second ring's taper touches the bore with its lower edge: sliding down (toward
// that edge) its film only diverges, cavitates at the trailing (upper) gas pressure and carries
// nothing: the asperities take the load. Sliding up it is a converging pad and floats.
TEST(RingFilm, TaperBuildsNoFilmTowardItsContactEdge) {
  RingFilm film(shipped_taper(), parameters());
  const RingFilmResult down = solve_ring_film(film, inputs(-5.0, 0.008, 200.0));
  const RingFilmResult up = solve_ring_film(film, inputs(5.0, 0.008, 200.0));
  std::printf("taper: down h = %.3f um (W_film %.2e N/m), up h = %.2f um\n", down.h_min_m * 1e6,
              down.hydrodynamic_load_N_per_m, up.h_min_m * 1e6);
  EXPECT_LT(std::abs(down.hydrodynamic_load_N_per_m), 1e-6 * 200.0);
  EXPECT_NEAR(down.asperity_load_N_per_m, 200.0, 1e-6);
  EXPECT_NEAR(down.wetted_width_m, 0.0, 1e-12);
  EXPECT_GT(up.hydrodynamic_load_N_per_m, 0.999 * 200.0);
  EXPECT_GT(up.h_min_m, 10 * 0.36e-6);
  // Separating from the liner faster than nothing resists, the state is damped (relaxed).
  RingFilmInputs s = inputs(-5.0, 0.008, 200.0);
  s.h_min_m = down.h_min_m - 0.05e-6;  // the asperities push harder than W
  const RingFilmResult r = film_rates(film, s);
  EXPECT_GT(r.dh_min_dt_m_s, 0.0);
  EXPECT_TRUE(r.relaxed);
  EXPECT_NEAR(r.hydrodynamic_load_N_per_m + r.asperity_load_N_per_m + r.separation_damping_N_per_m,
              200.0, 1e-8);
}

// A starved inlet takes only the oil the liner brings: in steady sliding the film's flux is
// the supply, so the film it leaves on the liner equals the supply (mass conservation), and it
// carries less than the flooded film at the same gap.
TEST(RingFilm, StarvedInletConservesTheOil) {
  ReynoldsFilm film(shipped_barrel(), 80);
  film.set_gap(2e-6, 0.0);
  FilmFlow f;
  f.sliding_velocity_m_s = 5.0;
  f.viscosity_Pa_s = 0.008;
  f.reference_split_z_m = 0.75e-3;
  const FilmSolution flooded = film.solve_with_squeeze(f, 0.0);
  EXPECT_FALSE(flooded.starved);
  EXPECT_NEAR(flooded.inlet_z_m, 1.5e-3, 1e-15);
  const double left_flooded = flooded.flux_out_m2_s / 5.0;  // 1.20 um (h_c / 2)
  // Between h_min / 2 = 1 um and the flooded film's 1.2 um the inlet moves toward the minimum.
  for (double supply : {0.9 * left_flooded, 0.97 * left_flooded}) {
    f.supply_film_m = supply;
    const FilmSolution s = film.solve_with_squeeze(f, 0.0);
    EXPECT_TRUE(s.starved);
    EXPECT_NEAR(s.flux_out_m2_s / 5.0 / supply, 1.0, 1e-6);
    EXPECT_LT(s.inlet_z_m, 1.5e-3);
    EXPECT_LT(s.load_N_per_m, flooded.load_N_per_m);
  }
  // Below h_min / 2 the layer fills the gap nowhere: no film.
  f.supply_film_m = 0.3 * left_flooded;
  const FilmSolution none = film.solve_with_squeeze(f, 0.0);
  EXPECT_TRUE(none.starved);
  EXPECT_NEAR(none.load_N_per_m, 0.0, 1e-9);
  EXPECT_EQ(none.friction_N_per_m(), 0.0);
  EXPECT_NEAR(none.flux_out_m2_s / 5.0 / f.supply_film_m, 1.0, 1e-12);
  f.supply_film_m = 2.0 * left_flooded;  // more than the flooded film takes: flooded
  const FilmSolution ample = film.solve_with_squeeze(f, 0.0);
  EXPECT_FALSE(ample.starved);
  EXPECT_DOUBLE_EQ(ample.load_N_per_m, flooded.load_N_per_m);
}

// Rough surfaces: the nominal separation may go below zero where the asperities carry more
// than GT's pressure at h = 0 allows (a sharp taper edge); the film's average gap stays > 0.
TEST(RingFilm, AverageGapKeepsTheFilmThroughContact) {
  const double s = 0.36e-6;
  // h_T - h = sigma (phi(3) - 3 Q(3)) at lambda = 3 (Q the upper tail).
  const double phi3 = std::exp(-4.5) / std::sqrt(2.0 * std::numbers::pi);
  EXPECT_NEAR((average_gap_m(3 * s, s) - 3 * s) / s, phi3 - 3 * 0.5 * std::erfc(3 / std::sqrt(2.0)),
              1e-12);
  EXPECT_NEAR(average_gap_m(0.0, s) / s, 1.0 / std::sqrt(2.0 * std::numbers::pi), 1e-12);
  EXPECT_GT(average_gap_m(-2 * s, s), 0.0);
  RingFilm film(shipped_taper(), parameters());
  const RingFilmResult r = solve_ring_film(film, inputs(-5.0, 0.008, 600.0));
  EXPECT_LT(r.h_min_m, 0.0);
  EXPECT_NEAR(r.asperity_load_N_per_m, 600.0, 1e-6);
}

// The asperity load and its centre from the per-ring table (cubic Hermite in h_min / sigma
// with the exact slopes) against the exact line load of the face's nodes, on the barrel, the
// taper and the oil ring's land with edge radii, at 32 graded cells as in the cycle: within
// 1e-7 of the load (relative, or 1e-9 N/m) and 1e-9 m of its centre, over h_min in -5 ... 8.5
// sigma (below -4 sigma the exact load is used).
TEST(RingFilm, AsperityTableMatchesTheExactLineLoad) {
  const double s = 0.36e-6;
  RingFilmParameters p = parameters(s, 32);
  p.grid_reference_roughness = 2.0;
  const FaceProfile land = land_face(shipped_barrel(), 0.8e-3, 0.1e-3);
  for (const FaceProfile& face : {shipped_barrel(), shipped_taper(), land}) {
    RingFilm film(face, p);
    double worst_load = 0.0, worst_centre = 0.0, worst_above = 0.0;
    int loaded = 0;
    for (int k = 0; k <= 1350; ++k) {
      // Off the table's nodes (step 1/64): an irrational stride.
      const double x = -5.0 + 13.5 * k / 1350.0 + 1e-3 * std::numbers::sqrt2;
      RingFilmInputs in = inputs(2.0, 0.008);
      in.h_min_m = x * s;
      const RingFilmResult r = film_rates(film, in);
      const ReynoldsFilm& f = film.film();
      const AsperityLoad e = x >= 8.0 ? AsperityLoad{}
                                      : asperity_line_load(p.asperity, f.node_z_m().data(),
                                                           f.node_nominal_gap_m().data(),
                                                           static_cast<int>(f.node_z_m().size()));
      const double err = std::abs(r.asperity_load_N_per_m - e.load_N_per_m);
      EXPECT_LE(err, 1e-7 * e.load_N_per_m + 1e-9) << "h_min/sigma " << x;
      if (e.load_N_per_m > 1e-2) worst_above = std::max(worst_above, err / e.load_N_per_m);
      if (e.load_N_per_m > 1e-6) {
        ++loaded;
        worst_load = std::max(worst_load, err / e.load_N_per_m);
        const double dc = std::abs(r.asperity_centre_z_m - e.centre_z_m());
        worst_centre = std::max(worst_centre, dc);
        EXPECT_LE(dc, 1e-9) << "h_min/sigma " << x;
      }
    }
    EXPECT_GT(loaded, 500);
    std::printf(
        "asperity table: worst relative load error %.2e (%.2e above 1e-2 N/m), centre %.2e m\n",
        worst_load, worst_above, worst_centre);
  }
}

}  // namespace
}  // namespace ringtwist::ringgas::lube
