#pragma once
// Ring cases for the mesh tests, in SI: the shipped top ring (symmetric, barrel face) and
// second ring (taper face, inner-bottom bevel), each with a small default grid.
#include <numbers>

#include "mesh/cross_section.hpp"
#include "mesh/polygon.hpp"
#include "mesh/ring_case.hpp"

namespace ringtwist::test {

inline mesh::RingCase top_ring() {
  mesh::RingCase c;
  c.name = "top";
  c.section.radial_width_m = 3.7e-3;
  c.section.height_m = 1.5e-3;
  c.section.face.shape = mesh::FaceShape::Barrel;
  c.section.face.barrel_drop_m = 8e-6;
  c.material = {1.6e11, 0.28, 7200.0};
  c.tangential_force_N = 13.0;
  c.bore_diameter_m = 90.2e-3;
  c.end_gap_m = 0.2e-3;
  c.groove.height_m = 1.53e-3;
  c.groove.root_diameter_m = 82.2e-3;
  mesh::set_default_grid(c, 9);
  return c;
}

inline mesh::RingCase second_ring() {
  mesh::RingCase c = top_ring();
  c.name = "second";
  c.section.height_m = 1.51e-3;
  c.section.face = mesh::FaceProfile{};
  c.section.face.shape = mesh::FaceShape::Taper;
  c.section.face.taper_angle_rad = 1.0 * std::numbers::pi / 180.0;
  c.section.inner.kind = mesh::InnerFeatureKind::Bevel;
  c.section.inner.side = mesh::Side::Bottom;
  c.section.inner.width_m = 0.5e-3;
  c.section.inner.depth_m = 0.4e-3;
  c.material = {1.15e11, 0.26, 7200.0};
  c.tangential_force_N = 9.0;
  c.end_gap_m = 0.205e-3;
  c.groove.height_m = 1.54e-3;
  mesh::set_default_grid(c, 9);
  return c;
}

/// The 41 x 41 grid of the shipped cases (cases/*.toml, [areas]).
inline void set_shipped_grid(mesh::RingCase& c) {
  c.axial_force_grid_N = {-3000, -2200, -1600, -1200, -900, -700, -550, -450, -360, -290, -230,
                          -180,  -140,  -110,  -85,   -65,  -50,  -38,  -28,  -20,  -14,  -9,
                          -5,    -2,    0,     2,     5,    9,    14,   20,   28,   38,   50,
                          65,    85,    110,   140,   180,  230,  290,  400};
  c.twisting_moment_grid_Nm = {-2.6,   -2,     -1.5,  -1.1,  -0.8,   -0.6,   -0.45, -0.35, -0.27,
                               -0.21,  -0.16,  -0.12, -0.09, -0.065, -0.045, -0.03, -0.02, -0.012,
                               -0.006, -0.002, 0,     0.002, 0.006,  0.012,  0.02,  0.03,  0.045,
                               0.065,  0.09,   0.12,  0.16,  0.21,   0.27,   0.35,  0.45,  0.6,
                               0.8,    1.1,    1.5,   2,     2.6};
}

/// Puts the barrel apex (the liner contact point) at the centroid height, so that the ring
/// tension has no lever arm. The apex shifts the centroid slightly: iterate to a fixed point.
/// The contact is held at the apex (no rolling: the barrel's rolling would resist the twist,
/// rolling_contact_test.cpp), so that the liner does not resist the twist: beam theory alone.
inline void put_liner_contact_at_centroid_height(mesh::RingCase& c) {
  c.model.rolling_contact = false;
  c.section.face.shape = mesh::FaceShape::Barrel;
  for (int k = 0; k < 8; ++k)
    c.section.face.barrel_apex_height_m =
        mesh::polygon_moments(mesh::make_cross_section(c.section).polygon).centroid.y();
}

}  // namespace ringtwist::test
