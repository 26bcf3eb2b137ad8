#include "mesh/light_gap.hpp"

namespace ringtwist::mesh {

LightGapSummary summarise_light_gap(const RingModel& model, const RingPosition& p) {
  LightGapSummary out;
  const std::vector<double>& w = model.weights();
  const double mirror = model.whole_ring() ? 1.0 : 2.0;
  bool open = false;
  for (std::size_t i = 0; i < p.sections.size(); ++i) {
    const SectionPosition& s = p.sections[i];
    if (s.light_gap_m > out.max_light_gap_m) {
      out.max_light_gap_m = s.light_gap_m;
      out.theta_of_max_rad = s.theta_rad;
    }
    if (!s.liner_contact) out.open_arc_rad += mirror * w[i];
    const bool gap = s.light_gap_m > kLightGapResolution_m;
    if (gap) {
      out.nonconforming_arc_rad += mirror * w[i];
      if (!open) out.nonconforming_stretches_rad.emplace_back(s.theta_rad, s.theta_rad);
      out.nonconforming_stretches_rad.back().second = s.theta_rad;
    }
    open = gap;
  }
  return out;
}

}  // namespace ringtwist::mesh
