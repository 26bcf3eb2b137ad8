#include "viz/value_text.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace ringtwist::viz {

std::string resolved_text(double v, double resolution, int significant) {
  if (!(resolution > 0.0) || !std::isfinite(resolution) || significant < 1)
    throw std::invalid_argument("resolved_text: the resolution must be a positive number");
  if (!std::isfinite(v)) return std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf");
  if (std::abs(v) < 0.5 * resolution) return "0";
  // Decimals allowed by the resolution and by the significant digits; the coarser wins.
  const int by_resolution = static_cast<int>(std::ceil(-std::log10(resolution) - 1e-9));
  const int magnitude = static_cast<int>(std::floor(std::log10(std::abs(v))));
  const int by_digits = significant - 1 - magnitude;
  const int decimals = std::min(by_resolution, by_digits);
  const double unit = std::pow(10.0, -decimals);
  const double rounded = std::round(v / unit) * unit;
  if (rounded == 0.0) return "0";
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", std::max(0, decimals), rounded);
  return b;
}

}  // namespace ringtwist::viz
