// The face path across a twist-mode ring carries the area matrices' area_face_m2 (a distorted
// bore's light gap) beside the end gap: both join the land above to the land below, so with
// equal areas they carry equal flows at every instant; without a face matrix (a round bore)
// the face path stays shut.
#include <gtest/gtest.h>

#include <memory>

#include "ringgas/cycle_solver.hpp"
#include "test_engines.hpp"

namespace ringtwist::ringgas {
namespace {

// Constant flank areas (the ring seated on its lower flank: open above, shut below) over a
// 2 x 2 grid; face path `face_m2` everywhere (none when negative).
std::shared_ptr<const AreaTable> table(double face_m2) {
  mesh::AreaMatrices m;
  m.axial_force_N = {-1e4, 1e4};
  m.twisting_moment_Nm = {-10, 10};
  m.area_above_m2 = {{1e-6, 1e-6}, {1e-6, 1e-6}};
  m.area_below_m2 = {{0.0, 0.0}, {0.0, 0.0}};
  if (face_m2 >= 0.0) m.area_face_m2 = {{face_m2, face_m2}, {face_m2, face_m2}};
  return std::make_shared<const AreaTable>(m);
}

const PathTotal& path(const CycleResult& r, const std::string& name) {
  for (const PathTotal& p : r.paths)
    if (p.name == name) return p;
  throw std::runtime_error("no path " + name);
}

TEST(FacePath, CarriesTheLightGapAreaBesideTheEndGap) {
  // Chamber held at 3 bar over the 1 bar crankcase: gas crosses the ring all cycle.
  EngineCase e = test::one_ring_engine(test::flat_trace(3e5));
  e.rings[0].mode = RingMode::Twist;
  e.rings[0].areas = table(-1.0);
  const CycleResult round = run_cycles(e);
  EXPECT_EQ(path(round, "top face (collapse)").forward_kg, 0.0);
  EXPECT_GT(path(round, "top end gap").forward_kg, 0.0);

  e.rings[0].areas = table(e.rings[0].end_gap_area_m2);
  const CycleResult distorted = run_cycles(e);
  const PathTotal& face = path(distorted, "top face (collapse)");
  const PathTotal& gap = path(distorted, "top end gap");
  EXPECT_GT(face.forward_kg, 0.0);
  // Same nodes, same area (to round-off of the bilinear lookup), same orifice law: the same
  // mass.
  EXPECT_NEAR(face.forward_kg, gap.forward_kg, 1e-12 * gap.forward_kg);
  EXPECT_NEAR(face.backward_kg, gap.backward_kg, 1e-12 * gap.forward_kg + 1e-30);
  // A second path as large as the end gap: more gas crosses the ring than through the gap alone.
  EXPECT_GT(face.forward_kg + gap.forward_kg, path(round, "top end gap").forward_kg);
  for (const CycleRow& row : distorted.rows)
    EXPECT_NEAR(row.rings[0].face_gap_area_m2, e.rings[0].end_gap_area_m2,
                1e-14 * e.rings[0].end_gap_area_m2);  // bilinear of a constant: round-off
}

}  // namespace
}  // namespace ringtwist::ringgas
