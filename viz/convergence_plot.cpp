#include "viz/convergence_plot.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "viz/line_chart.hpp"

namespace ringtwist::viz {

Image render_convergence(const ConvergenceSeries& s, const ConvergencePlotOptions& o) {
  const std::size_t n = s.objective.size();
  if (n == 0 || s.iterate.size() != n)
    throw std::invalid_argument(
        "convergence plot: needs one objective and one flag per evaluation");
  bool positive = true;
  for (double g : s.objective) positive = positive && g > 0 && std::isfinite(g);
  LineChart c;
  c.title = s.title;
  c.x_title = "evaluation";
  c.y_title = "objective G";
  c.log_y = positive;
  Curve every{"every evaluation", {}, {}, true}, best{"best iterate so far", {}, {}, false};
  double b = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i) {
    if (s.iterate[i]) b = std::min(b, s.objective[i]);
    every.x.push_back(static_cast<double>(i));
    every.y.push_back(s.objective[i]);
    best.x.push_back(static_cast<double>(i));
    best.y.push_back(std::isfinite(b) ? b : s.objective[i]);
  }
  c.curves = {best, every};
  return render_line_chart(c, {o.width, o.height});
}

}  // namespace ringtwist::viz
