#include "io/light_gap_csv.hpp"

#include <cstdio>
#include <numbers>

namespace ringtwist::io {

namespace {
constexpr const char* kHeader = "theta_deg,bore_deviation_um,light_gap_um,liner_contact\n";

void row(std::string& s, double theta, double deviation, double gap, bool contact) {
  char b[160];
  std::snprintf(b, sizeof b, "%.8g,%.8g,%.8g,%d\n", theta * 180.0 / std::numbers::pi,
                deviation * 1e6, gap * 1e6, contact ? 1 : 0);
  s += b;
}
}  // namespace

std::string light_gap_csv(const std::vector<double>& theta, const std::vector<double>& deviation,
                          const std::vector<double>& gap) {
  std::string s = kHeader;
  for (std::size_t i = 0; i < theta.size() && i < deviation.size() && i < gap.size(); ++i)
    row(s, theta[i], deviation[i], gap[i], !(gap[i] > 0.0));
  return s;
}

std::string light_gap_csv(const mesh::RingPosition& p) {
  std::string s = kHeader;
  for (const mesh::SectionPosition& x : p.sections)
    row(s, x.theta_rad, x.bore_deviation_m, x.light_gap_m, x.liner_contact);
  return s;
}

}  // namespace ringtwist::io
