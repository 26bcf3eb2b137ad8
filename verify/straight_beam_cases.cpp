#include "verify/straight_beam_cases.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <functional>
#include <string>

#include "fea/static_solver.hpp"

namespace ringtwist::verify {

namespace {
using Eigen::Vector3d;
using fea::Model;

// A stocky steel beam (L/h = 6) so that shear deformation is a visible part of the answer.
struct Beam {
  double L = 0.30, b = 0.02, h = 0.05;  // [m]: width along local z, depth along local y
  fea::Material steel{2.1e11, 0.3, 7850.0};
  [[nodiscard]] fea::SectionProperties section() const {
    fea::SectionProperties s;
    s.area_m2 = b * h;
    s.Iz_m4 = b * h * h * h / 12.0;  // bending in the local x-y plane
    s.Iy_m4 = h * b * b * b / 12.0;  // bending in the local x-z plane
    s.J_m4 = 0.7 * s.Iy_m4;          // any positive value: compared with T L / (G J)
    s.shear_area_y_m2 = 5.0 / 6.0 * s.area_m2;
    s.shear_area_z_m2 = 5.0 / 6.0 * s.area_m2;
    return s;
  }
  [[nodiscard]] double E() const { return steel.youngs_modulus_Pa; }
  [[nodiscard]] double G() const { return steel.shear_modulus_Pa(); }
};

// Frame of the beam in space: origin and rotation (identity = along global x).
struct Placement {
  Vector3d origin = Vector3d::Zero();
  Eigen::Matrix3d Q = Eigen::Matrix3d::Identity();
  [[nodiscard]] Vector3d ex() const { return Q.col(0); }
  [[nodiscard]] Vector3d ey() const { return Q.col(1); }
  [[nodiscard]] Vector3d ez() const { return Q.col(2); }
};

// A line of `elements` equal beams from the origin along ex; returns the model.
Model line_model(const Beam& beam, const Placement& p, int elements) {
  Model m;
  for (int i = 0; i <= elements; ++i) m.add_node(p.origin + p.ex() * (beam.L * i / elements));
  for (int i = 0; i < elements; ++i) m.add_beam(i, i + 1, beam.section(), beam.steel, p.ey());
  return m;
}

double solve_and_project(Model m, int node, bool rotation, const Vector3d& dir) {
  fea::StaticSolver solver(std::move(m));
  const fea::Solution s = solver.solve();
  return (rotation ? s.rotation(node) : s.translation(node)).dot(dir);
}

void add_cases(std::vector<CaseResult>& out, const Placement& p, const std::string& tag) {
  const Beam bm;
  const auto sec = bm.section();
  const double P = 1000.0, M = 50.0, T = 40.0;  // [N], [N m]
  const std::string ref = "SPEC 6.1";
  {
    Model m = line_model(bm, p, 1);
    m.clamp(0);
    m.add_load(1, P * p.ey());
    const double theory = P * std::pow(bm.L, 3) / (3 * bm.E() * sec.Iz_m4) +
                          P * bm.L / (bm.G() * sec.shear_area_y_m2);
    out.push_back(compare("cantilever, tip load along local y" + tag, "tip deflection [m]",
                          solve_and_project(m, 1, false, p.ey()), theory, kRoundOffTolerance, ref));
  }
  {
    Model m = line_model(bm, p, 1);
    m.clamp(0);
    m.add_load(1, P * p.ez());
    const double theory = P * std::pow(bm.L, 3) / (3 * bm.E() * sec.Iy_m4) +
                          P * bm.L / (bm.G() * sec.shear_area_z_m2);
    out.push_back(compare("cantilever, tip load along local z" + tag, "tip deflection [m]",
                          solve_and_project(m, 1, false, p.ez()), theory, kRoundOffTolerance, ref));
  }
  {
    Model m = line_model(bm, p, 1);
    m.clamp(0);
    m.add_load(1, Vector3d::Zero(), M * p.ez());
    out.push_back(compare("cantilever, tip moment" + tag, "tip rotation [rad]",
                          solve_and_project(m, 1, true, p.ez()), M * bm.L / (bm.E() * sec.Iz_m4),
                          kRoundOffTolerance, ref));
  }
  {
    Model m = line_model(bm, p, 1);
    m.clamp(0);
    m.add_load(1, Vector3d::Zero(), T * p.ex());
    out.push_back(compare("cantilever, torsion" + tag, "tip twist [rad]",
                          solve_and_project(m, 1, true, p.ex()), T * bm.L / (bm.G() * sec.J_m4),
                          kRoundOffTolerance, ref));
  }
  {
    Model m = line_model(bm, p, 1);
    m.clamp(0);
    m.add_load(1, P * p.ex());
    out.push_back(compare("bar, axial load" + tag, "elongation [m]",
                          solve_and_project(m, 1, false, p.ex()), P * bm.L / (bm.E() * sec.area_m2),
                          kRoundOffTolerance, ref));
  }
  {
    Model m = line_model(bm, p, 2);
    m.clamp(0);
    m.clamp(2);
    m.add_load(1, P * p.ey());
    const double theory = P * std::pow(bm.L, 3) / (192 * bm.E() * sec.Iz_m4) +
                          P * bm.L / (4 * bm.G() * sec.shear_area_y_m2);
    out.push_back(compare("fixed-fixed, central load" + tag, "central deflection [m]",
                          solve_and_project(m, 1, false, p.ey()), theory, kRoundOffTolerance, ref));
  }
}
}  // namespace

std::vector<CaseResult> straight_beam_cases() {
  std::vector<CaseResult> out;
  add_cases(out, Placement{}, "");
  Placement rotated;
  rotated.origin = Vector3d(0.3, -1.2, 2.5);
  rotated.Q = Eigen::AngleAxisd(0.83, Vector3d(1.0, -2.0, 3.0).normalized()).toRotationMatrix();
  add_cases(out, rotated, " (rotated in space)");
  return out;
}

}  // namespace ringtwist::verify
