// The film's graded cells (film_grid.hpp) and the oil ring's land: a flat land with rounded
// edges at a film ~ sigma, whose load is carried by the last few um of its edge radii.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "ringgas/lubrication/asperity_contact.hpp"
#include "ringgas/lubrication/film_grid.hpp"
#include "ringgas/lubrication/reynolds_film.hpp"

namespace ringtwist::ringgas::lube {
namespace {

const double kSigma = combined_roughness_m(0.2e-6, 0.3e-6);  // 0.36 um, the shipped rings'

// The shipped oil ring's lumped 2.95 mm face seen as its rails' 0.8 mm land, edge radius 0.1 mm.
FaceProfile oil_land() { return land_face(flat_face(2.95e-3), 0.8e-3, 0.1e-3); }

TEST(FilmGrid, FacesSpanTheFaceAndGradeTowardTheEdgeRadii) {
  const FaceProfile land = oil_land();
  const std::vector<double> z =
      film_cell_faces(land, {.cells = 32, .reference_film_m = 2 * kSigma, .uniform_share = 0.5});
  ASSERT_EQ(z.size(), 33u);
  EXPECT_EQ(z.front(), land.bottom_z_m());
  EXPECT_EQ(z.back(), land.top_z_m());
  double smallest = 1e300, z_smallest = 0.0, largest = 0.0;
  for (std::size_t i = 1; i < z.size(); ++i) {
    ASSERT_GT(z[i], z[i - 1]);
    if (z[i] - z[i - 1] < smallest) {
      smallest = z[i] - z[i - 1];
      z_smallest = 0.5 * (z[i] + z[i - 1]);
    }
    largest = std::max(largest, z[i] - z[i - 1]);
  }
  // The finest cells lie on the edge radii (within rho = 0.1 mm of an edge), the land's cells
  // are those of the uniform share (0.8 mm over 16 cells = 50 um, a little less with the
  // bracket's share), the finest several times narrower than the 25 um of a uniform grid.
  const double a = land.bottom_z_m(), b = land.top_z_m();
  EXPECT_LT(std::min(z_smallest - a, b - z_smallest), 0.1e-3);
  EXPECT_LT(smallest, 0.25 * (b - a) / 32);
  EXPECT_LT(largest, (b - a) / 16 * 1.0001);
  // Symmetric land, symmetric grid.
  for (std::size_t i = 0; i < z.size(); ++i) EXPECT_NEAR(z[i] - a, b - z[z.size() - 1 - i], 1e-12);
  // A flat pad (no recess variation) and h_ref = 0 give equal cells.
  for (const std::vector<double>& u :
       {film_cell_faces(flat_face(1e-3), {.cells = 8, .reference_film_m = 1e-6}),
        film_cell_faces(land, {.cells = 8, .reference_film_m = 0.0})})
    for (std::size_t i = 1; i < u.size(); ++i)
      EXPECT_NEAR(u[i] - u[i - 1], (u.back() - u.front()) / 8, 1e-15);
}

TEST(FilmGrid, BadInputIsRefused) {
  const FaceProfile land = oil_land();
  EXPECT_THROW(film_cell_faces(land, {.cells = 3}), std::invalid_argument);
  EXPECT_THROW(film_cell_faces(land, {.cells = 8, .reference_film_m = 1e-6, .uniform_share = 0}),
               std::invalid_argument);
  EXPECT_THROW(film_cell_faces(land, {.cells = 8, .reference_film_m = 1e-6, .uniform_share = 1.5}),
               std::invalid_argument);
  EXPECT_THROW(film_cell_faces(land, {.cells = 8,
                                      .reference_film_m = std::numeric_limits<double>::quiet_NaN()}),
               std::invalid_argument);
  // Faces that do not span the profile, or do not increase.
  EXPECT_THROW(ReynoldsFilm(land, std::vector<double>{0.0, 1e-4, 2e-4, 3e-4, 4e-4}, kSigma),
               std::invalid_argument);
  std::vector<double> z = uniform_cell_faces(land, 8);
  std::swap(z[3], z[4]);
  EXPECT_THROW(ReynoldsFilm(land, z, kSigma), std::invalid_argument);
}

// Pure sliding of the land at 10 m/s on a film h_min = sigma (V = 0, Reynolds condition): the
// load the film carries against the cells. The active set converges on every grid (it cycled
// on every grid before: a doubled release of cavity cells on the flat land overshoots, all
// cells re-cavitate, and the same four steps repeat; now the doubling stops at the first
// overshoot). The uniform and graded grids tend to the same load (768 cells: within 1e-4 of
// each other); at 96 cells the graded grid is within 1.5 % of it (measured 0.8 %), the uniform
// one 9 % low: its cells (8 um) are coarser than the wedge, the last sqrt(2 rho h) = 8.5 um of
// the edge radius.
TEST(FilmGrid, OilLandLoadConvergesOnTheGradedGrid) {
  const FaceProfile land = oil_land();
  FilmFlow f;
  f.sliding_velocity_m_s = 10.0;
  f.viscosity_Pa_s = 0.008;
  f.p_top_Pa = f.p_bottom_Pa = 1e5;
  f.reference_split_z_m = land.contact_z_m;
  const auto load = [&](int n, bool graded) {
    ReynoldsFilm film(land,
                      film_cell_faces(land, {.cells = n,
                                             .reference_film_m = graded ? 2 * kSigma : 0.0,
                                             .uniform_share = 0.5}),
                      kSigma);
    film.set_gap(kSigma, 0.0);
    return film.solve_with_squeeze(f, 0.0).load_N_per_m;
  };
  for (int n : {12, 24, 48, 192})
    for (bool graded : {false, true}) EXPECT_NO_THROW(load(n, graded)) << n << graded;
  const double ref = load(768, true);
  std::printf("land load at 768 cells: graded %.4f, uniform %.4f N/m; 96 cells: %.4f, %.4f\n",
              ref, load(768, false), load(96, true), load(96, false));
  EXPECT_NEAR(load(768, false) / ref, 1.0, 1e-4);
  EXPECT_NEAR(load(96, true) / ref, 1.0, 1.5e-2);
  EXPECT_LT(load(96, false) / ref, 0.95);
}

}  // namespace
}  // namespace ringtwist::ringgas::lube
