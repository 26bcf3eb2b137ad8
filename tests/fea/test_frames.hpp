#pragma once
// Small shared fixtures for the fea tests: a steel section with distinct properties in each
// plane, so that a swapped axis or modulus shows up as a wrong number.
#include <Eigen/Geometry>

#include "fea/material.hpp"
#include "fea/section_properties.hpp"

namespace ringtwist::test {

inline fea::Material steel() {
  return fea::Material{2.1e11, 0.3, 7850.0};
}

inline fea::SectionProperties test_section() {
  fea::SectionProperties s;
  s.area_m2 = 1.0e-3;
  s.Iy_m4 = 2.0e-8;
  s.Iz_m4 = 5.0e-8;
  s.J_m4 = 3.0e-8;
  s.shear_area_y_m2 = 0.8e-3;
  s.shear_area_z_m2 = 0.7e-3;
  return s;
}

/// An arbitrary rotation used to check invariance under rotating the whole model.
inline Eigen::Matrix3d test_rotation() {
  return Eigen::AngleAxisd(1.1, Eigen::Vector3d(0.3, -0.5, 0.8).normalized()).toRotationMatrix();
}

}  // namespace ringtwist::test
