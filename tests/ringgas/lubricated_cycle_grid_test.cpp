// The lubricated cycle (lubricated_cycle_test.cpp's case) against the film's cells: friction
// power per ring converges on the graded grid (film_grid.hpp) toward the same limit as the
// uniform grid, the default 32 cells within a stated tolerance of 192, and the fine grids run
// through the dead centres (docs/lubrication.md "Cells").
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "ringgas/cycle_solver.hpp"
#include "shipped_engine.hpp"

namespace ringtwist::ringgas {
namespace {

EngineCase lubricated(int cells, bool graded) {
  EngineCase e = test::shipped_engine();
  e.lubrication.enabled = true;
  e.lubrication.liner_temperature = lube::linear_liner_temperature(440.0, 380.0, 0.1058);
  e.rings[1].depth_below_top_ring_m = 6e-3;
  e.rings[2].depth_below_top_ring_m = 12e-3;
  e.rings[2].face_land_width_m = 0.8e-3;
  e.rings[2].face_edge_radius_m = 0.1e-3;
  e.lubrication.cells = cells;
  e.lubrication.graded_grid = graded;
  return e;
}

const CycleResult& at_cells(int cells, bool graded = true) {
  static std::map<std::pair<int, bool>, CycleResult> runs;
  const auto key = std::make_pair(cells, graded);
  auto it = runs.find(key);
  if (it == runs.end()) {
    it = runs.emplace(key, run_cycles(lubricated(cells, graded))).first;
    const CycleResult& r = it->second;
    std::printf("%s %3d cells: %d cycles, friction power %.3f / %.3f / %.3f W, blow-by %.4f mg\n",
                graded ? "graded " : "uniform", cells, r.cycles, r.friction_power_W[0],
                r.friction_power_W[1], r.friction_power_W[2], r.blowby_kg_per_cycle * 1e6);
  }
  return it->second;
}

// Graded: 32 (the default), 48, 96 against 192 cells. The distance to the finest grid shrinks
// with every refinement for every ring until it reaches the cycle's own noise (its results
// move by ~1e-5 with the last digits of the film: docs/lubrication.md "Cost"; distances below
// 1e-4 of the value count as converged); the default is within 0.3 % of 192 cells for the top
// and second rings and within 3 % for the oil ring's land (measured 0.02 %, 0.03 %, 1.8 %).
// The uniform grid at 192 cells (another discretisation of the same film) agrees with the
// graded one within 0.5 % (measured 0.1 %): both tend to the same limit. 192 cells run through
// the dead centres (the active set used to cycle there; reynolds_film.cpp).
TEST(LubricatedCycleGrid, FrictionPowerConvergesWithTheCells) {
  const CycleResult& finest = at_cells(192);
  ASSERT_TRUE(finest.converged);
  const double tolerance[3] = {3e-3, 3e-3, 3e-2};
  for (std::size_t k = 0; k < 3; ++k) {
    const double ref = finest.friction_power_W[k];
    double last = 1e300;
    for (int n : {32, 48, 96}) {
      const CycleResult& r = at_cells(n);
      EXPECT_TRUE(r.converged) << n;
      const double d = std::abs(r.friction_power_W[k] - ref);
      if (last > 1e-4 * std::abs(ref)) {
        EXPECT_LT(d, last) << "ring " << k << ", " << n << " cells";
      }
      last = d;
    }
    EXPECT_LT(std::abs(at_cells(32).friction_power_W[k] / ref - 1.0), tolerance[k]) << k;
    EXPECT_NEAR(at_cells(192, false).friction_power_W[k] / ref, 1.0, 5e-3) << k;
  }
  EXPECT_NEAR(at_cells(32).blowby_kg_per_cycle / finest.blowby_kg_per_cycle, 1.0, 2e-3);
}

// The cycle's thinnest film per ring (the minimum over the last cycle's output steps) at the
// default 32 cells against 192: within 0.5 % (top ring), 0.1 % (second, riding on its
// asperities) and 2 % (the oil ring's land), measured 0.16 %, 0.003 %, 0.8 %. The grid's
// reference film sigma / 10 (pack_model.cpp) is what brings the oil ring's there: with the
// 2 sigma used before the same 32 cells were 0.65 %, 0.02 % and 13.8 % off (its land's wedge
// and rupture, a few um from the edge radius's tangency, had cells of ~8 um); 96 cells are
// within 0.2 % for every ring.
double thinnest_film_m(const CycleResult& r, std::size_t ring) {
  EXPECT_FALSE(r.rows.empty());
  double h = 1e300;
  for (const CycleRow& row : r.rows) h = std::min(h, row.rings[ring].film_h_min_m);
  return h;
}

TEST(LubricatedCycleGrid, ThinnestFilmsConvergeWithTheCells) {
  const double tolerance[3] = {5e-3, 1e-3, 2e-2};
  for (std::size_t k = 0; k < 3; ++k) {
    const double ref = thinnest_film_m(at_cells(192), k);
    ASSERT_GT(std::abs(ref), 0.1 * 0.36e-6) << k;  // a film of a tenth of the roughness at least
    EXPECT_NEAR(thinnest_film_m(at_cells(32), k) / ref, 1.0, tolerance[k]) << "ring " << k;
    EXPECT_NEAR(thinnest_film_m(at_cells(96), k) / ref, 1.0, 2e-3) << "ring " << k;
  }
}

// The uniform grid the cycle used before: the oil ring's land is not converged at 24-48 cells
// (its power 1.8x and 1.3x the 192-cell value), which the graded grid fixes.
TEST(LubricatedCycleGrid, UniformGridMissesTheOilLandsWedge) {
  const double ref = at_cells(192).friction_power_W[2];
  EXPECT_GT(at_cells(24, false).friction_power_W[2] / ref, 1.5);
  EXPECT_GT(at_cells(48, false).friction_power_W[2] / ref, 1.2);
}

}  // namespace
}  // namespace ringtwist::ringgas
