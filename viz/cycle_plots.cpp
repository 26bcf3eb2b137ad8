#include "viz/cycle_plots.hpp"

#include <algorithm>

namespace ringtwist::viz {

Image render_pressure_plot(const ringgas::CycleResult& r, const CyclePlotOptions& o,
                           LineChartInfo* info) {
  return render_line_chart(pressure_chart(r, o), {o.width, o.height}, info);
}

Image render_position_plot(const ringgas::CycleResult& r, const std::vector<std::string>& names,
                           const CyclePlotOptions& o) {
  return render_line_chart(
      ring_chart(r, names, "ring positions (twist mode: scaled area ratio, Eq. 84)",
                 "height above the lower flank [um]", false, o,
                 [](const ringgas::RingState& s) { return s.position_m * 1e6; }),
      {o.width, o.height});
}

Image render_flow_plot(const ringgas::CycleResult& r, const CyclePlotOptions& o,
                       LineChartInfo* info) {
  return render_line_chart(flow_chart(r, o), {o.width, o.height}, info);
}

Image render_cumulative_flow_plot(const ringgas::CycleResult& r, double speed_rpm,
                                  const CyclePlotOptions& o, LineChartInfo* info) {
  return render_line_chart(cumulative_flow_chart(r, speed_rpm, o), {o.width, o.height}, info);
}

Image render_film_plot(const ringgas::CycleResult& r, const std::vector<std::string>& names,
                       const CyclePlotOptions& o) {
  // The nominal separation goes below 0 where the asperities carry the ring; the log axis
  // shows it at 1 nm.
  return render_line_chart(
      ring_chart(r, names, "minimum oil-film thickness", "minimum film [um]", true, o,
                 [](const ringgas::RingState& s) { return std::max(s.film_h_min_m * 1e6, 1e-3); }),
      {o.width, o.height});
}

Image render_friction_plot(const ringgas::CycleResult& r, const std::vector<std::string>& names,
                           const CyclePlotOptions& o) {
  return render_line_chart(
      ring_chart(r, names, "liner friction on the rings (positive: up)", "friction force [N]",
                 false, o, [](const ringgas::RingState& s) { return s.friction_N; }),
      {o.width, o.height});
}

}  // namespace ringtwist::viz
