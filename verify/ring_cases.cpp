#include "verify/ring_cases.hpp"

#include <cmath>
#include <functional>
#include <numbers>
#include <string>

#include "fea/static_solver.hpp"
#include "verify/straight_beam_cases.hpp"

namespace ringtwist::verify {

namespace {
constexpr double kPi = std::numbers::pi;
using Eigen::Vector3d;

double polygon_factor(int N) {
  return (kPi / N) / std::sin(kPi / N);
}

fea::Solution solve(RingFrame& ring) {
  fea::StaticSolver solver(std::move(ring.model));
  return solver.solve();
}

// Tolerance for a curved problem at N elements: discretisation bound plus round-off.
double curved_tolerance(int N) {
  return kCurvedErrorConstant / (double(N) * N) + kRoundOffTolerance;
}

// Observed order of convergence from the errors at N/2 and N elements.
CaseResult order_row(const std::string& name, const std::function<double(int)>& fe, double limit,
                     int N) {
  const double e1 = std::abs(fe(N / 2) - limit), e2 = std::abs(fe(N) - limit);
  return compare(name,
                 "observed order (N = " + std::to_string(N / 2) + ", " + std::to_string(N) + ")",
                 std::log2(e1 / e2), 2.0, 0.1, "straight elements: error ~ c/N^2");
}
}  // namespace

RingSection VerificationRing::asymmetric() const {
  RingSection s = symmetric;
  s.I_rz_m4 = 0.3 * std::sqrt(s.I_rr_m4 * s.I_zz_m4);
  return s;
}

double closed_ring_twist_rad(const VerificationRing& v, const RingSection& s, int N, double m) {
  RingFrame ring = closed_ring(v.radius_m, N, s, v.material);
  const double arc = 2.0 * kPi * v.radius_m / N;
  for (int i = 0; i < N; ++i) ring.model.add_load(i, Vector3d::Zero(), m * arc * ring.e_theta(i));
  restrain_closed_ring_rigid_modes(ring);
  const int probe = N / 8;
  const Vector3d et = ring.e_theta(probe);
  return solve(ring).rotation(probe).dot(et);
}

double closed_ring_expansion_m(const VerificationRing& v, int N, double q) {
  RingFrame ring = closed_ring(v.radius_m, N, v.symmetric, v.material);
  const double arc = 2.0 * kPi * v.radius_m / N;
  for (int i = 0; i < N; ++i) ring.model.add_load(i, q * arc * ring.e_r(i));
  restrain_closed_ring_rigid_modes(ring);
  const int probe = N / 8;
  const Vector3d er = ring.e_r(probe);
  return solve(ring).translation(probe).dot(er);
}

SplitRingRadialResult split_ring_radial(const VerificationRing& v, int N, double q) {
  const int M = N / 2;
  RingFrame ring = half_ring(v.radius_m, M, v.symmetric, v.material);
  const double arc = kPi * v.radius_m / M;
  for (int i = 1; i <= M; ++i) ring.model.add_load(i, q * (i == M ? 0.5 : 1.0) * arc * ring.e_r(i));
  // Symmetry at theta = 0 (u_theta = 0, no rotation about e_r, e_z) plus the radial and
  // out-of-plane rigid motions: all six DOFs of node 0.
  ring.model.clamp(0);
  RingFrame geometry = ring;
  const fea::Solution s = solve(ring);
  SplitRingRadialResult r;
  auto radial = [&](int i) { return s.translation(i).dot(geometry.e_r(i)); };
  r.radial_at_quarter_m = radial(M / 2);
  r.radial_at_gap_m = radial(M);
  double integral = 0.0;  // trapezoid rule over the nodes
  for (int i = 0; i < M; ++i) integral += 0.5 * (radial(i) + radial(i + 1)) * (kPi / M);
  r.extra_area_m2 = 2.0 * v.radius_m * integral;
  r.gap_change_m = -2.0 * s.translation(M).dot(geometry.e_theta(M));
  return r;
}

double split_ring_out_of_plane_m(const VerificationRing& v, int N, double P) {
  const int M = N / 2;
  RingFrame ring = half_ring(v.radius_m, M, v.symmetric, v.material);
  ring.model.add_load(M, P * Vector3d::UnitZ());
  ring.model.clamp(0);  // antisymmetry at theta = 0 plus the in-plane rigid motions
  return 2.0 * solve(ring).translation(M).z();
}

DiametralResult diametral_loads(const VerificationRing& v, int N, double P) {
  RingFrame ring = closed_ring(v.radius_m, N, v.symmetric, v.material);
  ring.model.add_load(0, -P * ring.e_r(0));
  ring.model.add_load(N / 2, -P * ring.e_r(N / 2));
  restrain_closed_ring_rigid_modes(ring);
  RingFrame geometry = ring;
  const fea::Solution s = solve(ring);
  DiametralResult d;
  d.along_m = s.translation(0).dot(geometry.e_r(0)) + s.translation(N / 2).dot(geometry.e_r(N / 2));
  d.across_m = s.translation(N / 4).dot(geometry.e_r(N / 4)) +
               s.translation(3 * N / 4).dot(geometry.e_r(3 * N / 4));
  return d;
}

std::vector<CaseResult> ring_cases(const VerificationRing& v) {
  std::vector<CaseResult> out;
  const int N = v.elements;
  const double R = v.radius_m;
  const double E = v.material.youngs_modulus_Pa, G = v.material.shear_modulus_Pa();
  const RingSection& s = v.symmetric;

  // 6.2 closed ring, uniform twisting moment m and uniform radial load q: exact N-gon.
  const double m = 1.0;  // [N m / m]
  for (const auto& [label, sec] :
       {std::pair{"symmetric", s}, std::pair{"asymmetric", v.asymmetric()}}) {
    const double theory = m * R * R / (E * sec.I_rr_m4) * polygon_factor(N);
    out.push_back(
        compare(std::string("closed ring, uniform twisting moment, ") + label + " section",
                "twist [rad]", closed_ring_twist_rad(v, sec, N, m), theory, kRoundOffTolerance,
                "SPEC 6.2: phi = m R^2/(E I_rr) (pi/N)/sin(pi/N)"));
  }
  const double q = 1000.0;  // [N/m]
  out.push_back(compare("closed ring, uniform radial load", "radial expansion [m]",
                        closed_ring_expansion_m(v, N, q),
                        q * R * R / (E * s.area_m2) * polygon_factor(N), kRoundOffTolerance,
                        "SPEC 6.2: u = q R^2/(E A) (pi/N)/sin(pi/N)"));

  // 6.3 split ring, uniform radial load (in-plane: I = I_zz, shear along e_r).
  {
    const double I = s.I_zz_m4;
    const double alpha = I / (s.area_m2 * R * R);
    const double beta = E * I / (G * s.shear_area_r_m2 * R * R);
    const double u0 = q * std::pow(R, 4) / (E * I);
    auto delta_r = [&](double t) {
      return u0 * ((1 + alpha) * (1 - std::cos(t) + 0.5 * t * std::sin(t)) +
                   beta * 0.5 * t * std::sin(t));
    };
    const SplitRingRadialResult fe = split_ring_radial(v, N, q);
    const double tol = curved_tolerance(N);
    const std::string ref = "Eq. 20 + axial/shear terms (uncoupled energy)";
    out.push_back(compare("split ring, uniform radial load",
                          "radial displacement at theta=pi/2 [m]", fe.radial_at_quarter_m,
                          delta_r(kPi / 2), tol, ref));
    out.push_back(compare("split ring, uniform radial load", "radial displacement at theta=pi [m]",
                          fe.radial_at_gap_m, delta_r(kPi), tol, ref));
    const double area = 3 * kPi * q * std::pow(R, 5) / (E * I) * (1 + alpha + beta / 3);
    out.push_back(compare("split ring, uniform radial load", "extra flow area, Eq. 21 [m^2]",
                          fe.extra_area_m2, area, tol, "Eq. 21 x (1 + alpha + beta/3)"));
    const double gap = 3 * kPi * u0 * (1 + (alpha + beta) / 3);
    out.push_back(compare("split ring, uniform radial load", "gap change [m]", fe.gap_change_m, gap,
                          tol, "SPEC 6.3: 3 pi q R^4/(EI) [1 + (alpha+beta)/3]"));
    out.push_back(order_row(
        "split ring, uniform radial load, gap change",
        [&](int n) { return split_ring_radial(v, n, q).gap_change_m; }, gap, N));
  }

  // 6.4 split ring out of plane: opposed axial forces P at the gap ends.
  {
    const double P = 1.0;
    const double theory = kPi * P * std::pow(R, 3) * (1 / (E * s.I_rr_m4) + 3 / (G * s.J_m4)) +
                          2 * kPi * P * R / (G * s.shear_area_z_m2);
    out.push_back(compare("split ring, opposed axial forces at the gap",
                          "relative axial displacement [m]", split_ring_out_of_plane_m(v, N, P),
                          theory, curved_tolerance(N), "SPEC 6.4"));
    out.push_back(order_row(
        "split ring, out of plane", [&](int n) { return split_ring_out_of_plane_m(v, n, P); },
        theory, N));
  }

  // 6.5 closed ring, two diametral point loads P (compressive).
  {
    const double P = 10.0;
    const double I = s.I_zz_m4;
    const double alpha = I / (s.area_m2 * R * R);
    const double beta = E * I / (G * s.shear_area_r_m2 * R * R);
    const double u0 = P * std::pow(R, 3) / (E * I);
    const double along = -u0 * ((kPi / 4 - 2 / kPi) + kPi / 4 * (alpha + beta));
    const double across = u0 * ((2 / kPi - 0.5) + (beta - alpha) / 2);
    const DiametralResult fe = diametral_loads(v, N, P);
    out.push_back(compare("closed ring, diametral loads", "diameter change along the loads [m]",
                          fe.along_m, along, curved_tolerance(N),
                          "SPEC 6.5 (Roark 9.2.1, straight limit)"));
    out.push_back(compare("closed ring, diametral loads", "diameter change across the loads [m]",
                          fe.across_m, across, curved_tolerance(N),
                          "SPEC 6.5 (Roark 9.2.1, straight limit)"));
    out.push_back(order_row(
        "closed ring, diametral loads, along",
        [&](int n) { return diametral_loads(v, n, P).along_m; }, along, N));
  }
  return out;
}

}  // namespace ringtwist::verify
