#include "verify/ring_frame.hpp"

#include <cmath>
#include <numbers>

#include "fea/error.hpp"
#include "fea/principal_axes.hpp"

namespace ringtwist::verify {

namespace {
constexpr double kPi = std::numbers::pi;

fea::SectionProperties principal_section(const RingSection& s, double& alpha) {
  const fea::PrincipalAxes2D p = fea::principal_axes(s.I_rr_m4, s.I_zz_m4, s.I_rz_m4);
  alpha = p.angle_rad;
  fea::SectionProperties out;
  out.area_m2 = s.area_m2;
  out.Iy_m4 = p.I1_m4;
  out.Iz_m4 = p.I2_m4;
  out.J_m4 = s.J_m4;
  out.shear_area_y_m2 = s.shear_area_r_m2;
  out.shear_area_z_m2 = s.shear_area_z_m2;
  return out;
}

RingFrame ring_on_angles(double R, const std::vector<double>& theta, bool closed,
                         const RingSection& s, const fea::Material& m) {
  RingFrame ring;
  ring.radius_m = R;
  ring.theta_rad = theta;
  for (double t : theta) ring.model.add_node(R * Eigen::Vector3d(std::cos(t), std::sin(t), 0.0));
  double alpha = 0.0;
  const fea::SectionProperties sec = principal_section(s, alpha);
  const int n = static_cast<int>(theta.size());
  const int beams = closed ? n : n - 1;
  for (int i = 0; i < beams; ++i) {
    const int j = (i + 1) % n;
    const Eigen::Vector3d mid = ring.model.node(i) + ring.model.node(j);
    const Eigen::Vector3d er = Eigen::Vector3d(mid.x(), mid.y(), 0.0).normalized();
    const Eigen::Vector3d axis1 = std::cos(alpha) * er + std::sin(alpha) * Eigen::Vector3d::UnitZ();
    ring.model.add_beam(i, j, sec, m, axis1);
  }
  return ring;
}
}  // namespace

double rectangle_torsion_constant(double a, double b) {
  const double w = std::max(a, b), t = std::min(a, b);  // long and short sides
  double sum = 0.0;
  for (int n = 1; n < 200; n += 2) sum += std::tanh(n * kPi * w / (2.0 * t)) / std::pow(n, 5);
  return t * t * t * w / 3.0 * (1.0 - 192.0 / std::pow(kPi, 5) * (t / w) * sum);
}

RingSection RingSection::rectangle(double b, double h) {
  RingSection s;
  s.area_m2 = b * h;
  s.I_rr_m4 = b * h * h * h / 12.0;
  s.I_zz_m4 = h * b * b * b / 12.0;
  s.I_rz_m4 = 0.0;
  s.J_m4 = rectangle_torsion_constant(b, h);
  s.shear_area_r_m2 = s.shear_area_z_m2 = 5.0 / 6.0 * s.area_m2;
  return s;
}

Eigen::Vector3d RingFrame::e_r(int node) const {
  return {std::cos(theta_rad[node]), std::sin(theta_rad[node]), 0.0};
}
Eigen::Vector3d RingFrame::e_theta(int node) const {
  return {-std::sin(theta_rad[node]), std::cos(theta_rad[node]), 0.0};
}

RingFrame closed_ring(double R, int N, const RingSection& s, const fea::Material& m) {
  if (N < 4) throw fea::ModelError("closed ring needs at least 4 elements");
  std::vector<double> theta(N);
  for (int i = 0; i < N; ++i) theta[i] = 2.0 * kPi * i / N;
  return ring_on_angles(R, theta, true, s, m);
}

RingFrame half_ring(double R, int M, const RingSection& s, const fea::Material& m) {
  if (M < 2) throw fea::ModelError("half ring needs at least 2 elements");
  std::vector<double> theta(M + 1);
  for (int i = 0; i <= M; ++i) theta[i] = kPi * i / M;
  return ring_on_angles(R, theta, false, s, m);
}

void restrain_closed_ring_rigid_modes(RingFrame& ring) {
  const int N = static_cast<int>(ring.theta_rad.size());
  if (N % 4 != 0) throw fea::ModelError("closed ring restraints need N divisible by 4");
  using fea::Dof;
  ring.model.restrain(0, Dof::Uy);      // tangential at theta = 0
  ring.model.restrain(N / 4, Dof::Ux);  // tangential at theta = pi/2
  ring.model.restrain(N / 2, Dof::Uy);  // tangential at theta = pi
  for (int k : {0, N / 4, N / 2}) ring.model.restrain(k, Dof::Uz);
}

}  // namespace ringtwist::verify
