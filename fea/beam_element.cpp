#include "fea/beam_element.hpp"

#include <cmath>

#include "fea/error.hpp"

namespace ringtwist::fea {

namespace {
// One principal-plane bending/shear block. `sign` = +1 for the x-y plane (v, rz) and -1 for
// the x-z plane (w, ry), where a positive rotation about y lowers w.
void add_bending_block(Matrix12& k, int t, int r, double EI, double phi, double L, double sign) {
  const double c = EI / (1.0 + phi);
  const double k_tt = 12.0 * c / (L * L * L);
  const double k_tr = sign * 6.0 * c / (L * L);
  const double k_rr = (4.0 + phi) * c / L;
  const double k_rr_far = (2.0 - phi) * c / L;
  const int tj = t + 6, rj = r + 6;
  k(t, t) = k_tt;
  k(tj, tj) = k_tt;
  k(t, tj) = -k_tt;
  k(tj, t) = -k_tt;
  k(r, r) = k_rr;
  k(rj, rj) = k_rr;
  k(r, rj) = k_rr_far;
  k(rj, r) = k_rr_far;
  k(t, r) = k_tr;
  k(r, t) = k_tr;
  k(t, rj) = k_tr;
  k(rj, t) = k_tr;
  k(tj, r) = -k_tr;
  k(r, tj) = -k_tr;
  k(tj, rj) = -k_tr;
  k(rj, tj) = -k_tr;
}
}  // namespace

Matrix12 timoshenko_local_stiffness(const SectionProperties& s, const Material& m, double L) {
  if (!(L > 0.0) || !std::isfinite(L)) throw ModelError("beam length must be > 0 m");
  const double E = m.youngs_modulus_Pa;
  const double G = m.shear_modulus_Pa();
  Matrix12 k = Matrix12::Zero();
  const double ea = E * s.area_m2 / L;
  k(0, 0) = ea;
  k(6, 6) = ea;
  k(0, 6) = -ea;
  k(6, 0) = -ea;
  const double gj = G * s.J_m4 / L;
  k(3, 3) = gj;
  k(9, 9) = gj;
  k(3, 9) = -gj;
  k(9, 3) = -gj;
  const double phi_y = 12.0 * E * s.Iz_m4 / (G * s.shear_area_y_m2 * L * L);
  const double phi_z = 12.0 * E * s.Iy_m4 / (G * s.shear_area_z_m2 * L * L);
  add_bending_block(k, 1, 5, E * s.Iz_m4, phi_y, L, +1.0);
  add_bending_block(k, 2, 4, E * s.Iy_m4, phi_z, L, -1.0);
  return k;
}

Eigen::Matrix3d direction_cosines(const Eigen::Vector3d& xi, const Eigen::Vector3d& xj,
                                  const Eigen::Vector3d& reference) {
  const Eigen::Vector3d d = xj - xi;
  const double L = d.norm();
  if (!(L > 0.0)) throw ModelError("beam element has zero length");
  const Eigen::Vector3d ex = d / L;
  const Eigen::Vector3d zc = ex.cross(reference);
  const double rn = reference.norm();
  if (!(rn > 0.0) || zc.norm() < 1e-9 * rn)
    throw ModelError("beam reference vector is zero or parallel to the element axis");
  const Eigen::Vector3d ez = zc.normalized();
  const Eigen::Vector3d ey = ez.cross(ex);
  Eigen::Matrix3d lambda;
  lambda.row(0) = ex.transpose();
  lambda.row(1) = ey.transpose();
  lambda.row(2) = ez.transpose();
  return lambda;
}

Matrix12 element_transformation(const Eigen::Matrix3d& lambda) {
  Matrix12 T = Matrix12::Zero();
  for (int b = 0; b < 4; ++b) T.block<3, 3>(3 * b, 3 * b) = lambda;
  return T;
}

Matrix12 global_beam_stiffness(const SectionProperties& s, const Material& m,
                               const Eigen::Vector3d& xi, const Eigen::Vector3d& xj,
                               const Eigen::Vector3d& reference) {
  const Matrix12 T = element_transformation(direction_cosines(xi, xj, reference));
  return T.transpose() * timoshenko_local_stiffness(s, m, (xj - xi).norm()) * T;
}

}  // namespace ringtwist::fea
