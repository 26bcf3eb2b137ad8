#include "mesh/bore_distortion.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "common/number_text.hpp"
#include "mesh/ring_case.hpp"

namespace ringtwist::mesh {

namespace {
constexpr double kTwoPi = 2.0 * std::numbers::pi;

double measured(const BoreDistortion& d, double theta) {
  const std::vector<double>& a = d.measured_angle_rad;
  const std::vector<double>& v = d.measured_deviation_m;
  double t = std::fmod(theta, kTwoPi);
  if (t < 0.0) t += kTwoPi;
  // a.front() = 0 and a.back() = 2 pi: t lies in one interval [a[i], a[i + 1]].
  const std::size_t i = std::min<std::size_t>(
      static_cast<std::size_t>(std::upper_bound(a.begin(), a.end(), t) - a.begin()),
      a.size() - 1) - 1;
  const double s = (t - a[i]) / (a[i + 1] - a[i]);
  return (1.0 - s) * v[i] + s * v[i + 1];
}

void require(bool ok, const std::string& field, const std::string& message) {
  if (!ok) throw CaseError(field, message);
}
}  // namespace

double bore_deviation_m(const BoreDistortion& d, double theta) {
  double delta = 0.0;
  for (const BoreHarmonic& h : d.harmonics)
    delta += h.amplitude_m * std::cos(h.order * theta - h.phase_rad);
  if (!d.measured_angle_rad.empty()) delta += measured(d, theta);
  return delta;
}

double bore_deviation_bound_m(const BoreDistortion& d) {
  double bound = 0.0;
  for (const BoreHarmonic& h : d.harmonics) bound += std::abs(h.amplitude_m);
  double table = 0.0;
  for (double v : d.measured_deviation_m) table = std::max(table, std::abs(v));
  return bound + table;
}

bool bore_distortion_symmetric(const BoreDistortion& d) {
  for (const BoreHarmonic& h : d.harmonics)
    if (h.order > 0 && h.amplitude_m != 0.0 && std::abs(std::sin(h.phase_rad)) > 1e-12)
      return false;
  for (double t : d.measured_angle_rad)
    if (std::abs(measured(d, t) - measured(d, -t)) > kBoreSymmetryTolerance_m) return false;
  return true;
}

void validate_bore_distortion(const BoreDistortion& d, int sections, double radial_room_m) {
  for (std::size_t k = 0; k < d.harmonics.size(); ++k) {
    const BoreHarmonic& h = d.harmonics[k];
    const std::string f = "bore.distortion[" + std::to_string(k) + "].";
    require(h.order >= 0 && h.order <= kMaxBoreOrder, f + "order",
            "must be an integer in [0, " + std::to_string(kMaxBoreOrder) + "], got " +
                std::to_string(h.order));
    const int needed = kSectionsPerBoreOrder * h.order + 1;
    require(sections >= needed, f + "order",
            "order " + std::to_string(h.order) + " needs model.sections >= " +
                std::to_string(needed) + " (" + std::to_string(kSectionsPerBoreOrder) +
                " per order), got " + std::to_string(sections));
    require(std::isfinite(h.amplitude_m) && h.amplitude_m >= 0.0 &&
                h.amplitude_m <= kMaxBoreDeviation_m,
            f + "amplitude_um",
            "must be in [0, " + number_text(kMaxBoreDeviation_m * 1e6) + "] um, got " +
                number_text(h.amplitude_m * 1e6) + " um (a negative sign is phase_deg + 180)");
    require(std::isfinite(h.phase_rad), f + "phase_deg", "must be finite");
  }
  const std::vector<double>& a = d.measured_angle_rad;
  const std::vector<double>& v = d.measured_deviation_m;
  require(a.size() == v.size(), "bore.radius_csv", "angles and deviations differ in number");
  if (!a.empty()) {
    require(a.size() >= 3, "bore.radius_csv", "needs at least 3 rows, got " +
                                                  std::to_string(a.size()));
    require(a.front() == 0.0 && std::abs(a.back() - kTwoPi) < 1e-12, "bore.radius_csv",
            "the angles must run from 0 to 360 deg (the last row repeating the first)");
    for (std::size_t i = 0; i < a.size(); ++i) {
      require(std::isfinite(a[i]) && std::isfinite(v[i]), "bore.radius_csv",
              "row " + std::to_string(i + 1) + ": angle and deviation must be finite");
      if (i > 0)
        require(a[i] > a[i - 1], "bore.radius_csv",
                "row " + std::to_string(i + 1) + ": the angles must increase strictly");
      require(std::abs(v[i]) <= kMaxBoreDeviation_m, "bore.radius_csv",
              "row " + std::to_string(i + 1) + ": deviation must be within +- " +
                  number_text(kMaxBoreDeviation_m * 1e6) + " um, got " + number_text(v[i] * 1e6) +
                  " um");
    }
    require(std::abs(v.back() - v.front()) <= 1e-9, "bore.radius_csv",
            "the 360 deg row must repeat the 0 deg row's deviation (" +
                number_text(v.front() * 1e6) + " um), got " + number_text(v.back() * 1e6) + " um");
  }
  const double bound = bore_deviation_bound_m(d);
  require(bound < radial_room_m, d.harmonics.empty() ? "bore.radius_csv" : "bore.distortion",
          "the deviations add up to " + number_text(bound * 1e6) +
              " um, not less than the ring's radial room behind it (inner face to groove root, " +
              number_text(radial_room_m * 1e6) +
              " um): the ring would reach the groove root, which the model has no contact for");
}

}  // namespace ringtwist::mesh
