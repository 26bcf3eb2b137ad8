#include "viz/axis_ticks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace ringtwist::viz {

namespace {
std::string text_of(double v, double step) {
  if (std::abs(v) < 1e-9 * step) v = 0.0;  // no "-0" and no round-off tails
  const double a = std::abs(v);
  char b[48];
  if (a != 0.0 && (a >= 1e6 || a < 1e-4)) {
    std::snprintf(b, sizeof b, "%.3g", v);
    return b;
  }
  int decimals = std::max(0, static_cast<int>(std::ceil(-std::log10(step) - 1e-9)));
  // 2.5 x 10^k needs one more digit than its power of ten
  const double lead = step / std::pow(10.0, std::floor(std::log10(step) + 1e-12));
  if (std::abs(lead - 2.5) < 1e-6) ++decimals;
  std::snprintf(b, sizeof b, "%.*f", std::min(decimals, 10), v);
  return b;
}

std::vector<Tick> ticks_at(double lo, double hi, double step) {
  std::vector<Tick> t;
  const double first = std::ceil(lo / step - 1e-9) * step;
  for (int i = 0;; ++i) {
    const double v = first + i * step;
    if (v > hi + 1e-9 * step) break;
    t.push_back({v, text_of(v, step)});
  }
  return t;
}

// The smallest round step that gives at most max_ticks ticks, and at least two.
std::vector<Tick> linear_ticks(double lo, double hi, int max_ticks) {
  const double raw = (hi - lo) / std::max(1, max_ticks - 1);
  for (double mag = std::pow(10.0, std::floor(std::log10(raw))) / 10; mag < raw * 100; mag *= 10)
    for (double s : {1.0, 2.0, 2.5, 5.0}) {
      std::vector<Tick> t = ticks_at(lo, hi, s * mag);
      if (static_cast<int>(t.size()) <= max_ticks) {
        if (t.size() >= 2) return t;
        // Too few round numbers inside: the range's ends.
        return {{lo, text_of(lo, (hi - lo) / 10)}, {hi, text_of(hi, (hi - lo) / 10)}};
      }
    }
  return {{lo, text_of(lo, (hi - lo) / 10)}, {hi, text_of(hi, (hi - lo) / 10)}};
}
}  // namespace

void axis_range(double& lo, double& hi, bool log) {
  if (hi > lo) return;
  const double v = lo;
  if (log) {
    lo = v / 1.25;
    hi = v * 1.25;
  } else {
    const double d = v != 0.0 ? 0.1 * std::abs(v) : 1.0;
    lo = v - d;
    hi = v + d;
  }
}

std::vector<Tick> axis_ticks(double lo, double hi, int max_ticks, bool log) {
  max_ticks = std::max(2, max_ticks);
  if (!(hi > lo)) return {};
  if (!log) return linear_ticks(lo, hi, max_ticks);
  const int k0 = static_cast<int>(std::ceil(std::log10(lo) - 1e-9));
  const int k1 = static_cast<int>(std::floor(std::log10(hi) + 1e-9));
  auto label = [](double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%g", v);
    return std::string(b);
  };
  std::vector<Tick> t;
  // Two or three decades: 1-2-5 steps when they fit, else the decades alone.
  if (k1 - k0 + 1 >= 2 && k1 - k0 + 1 <= 3) {
    for (int k = k0 - 1; k <= k1; ++k)
      for (double m : {1.0, 2.0, 5.0}) {
        const double v = m * std::pow(10.0, k);
        if (v >= lo * (1 - 1e-9) && v <= hi * (1 + 1e-9)) t.push_back({v, label(v)});
      }
    if (static_cast<int>(t.size()) <= max_ticks) return t;
    t.clear();
  }
  if (k1 - k0 + 1 >= 2) {
    const int every = (k1 - k0 + max_ticks) / max_ticks;
    for (int k = k0; k <= k1; k += every) t.push_back({std::pow(10.0, k), label(std::pow(10.0, k))});
    return t;
  }
  for (int k = k0 - 1; k <= k1; ++k)
    for (double m : {1.0, 2.0, 5.0}) {
      const double v = m * std::pow(10.0, k);
      if (v >= lo * (1 - 1e-9) && v <= hi * (1 + 1e-9)) t.push_back({v, label(v)});
    }
  if (t.size() >= 2 && static_cast<int>(t.size()) <= max_ticks) return t;
  return linear_ticks(lo, hi, max_ticks);
}

std::vector<Tick> index_axis_ticks(const std::vector<double>& grid, int max_ticks) {
  const int n = static_cast<int>(grid.size());
  const int every = std::max(1, (n - 1 + max_ticks - 2) / std::max(1, max_ticks - 1));
  std::vector<Tick> t;
  for (int i = 0; i < n; i += every) {
    char b[32];
    std::snprintf(b, sizeof b, "%.4g", std::abs(grid[i]) < 1e-12 ? 0.0 : grid[i]);
    t.push_back({static_cast<double>(i), b});
  }
  return t;
}

}  // namespace ringtwist::viz
