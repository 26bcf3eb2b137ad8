#pragma once
// Where a ring fails to conform to its bore: a summary of the radial light gap of one solved
// position (SectionPosition::light_gap_m, liner_contact) for reports.
#include <utility>
#include <vector>

#include "mesh/ring_model.hpp"

namespace ringtwist::mesh {

struct LightGapSummary {
  double max_light_gap_m = 0.0;   ///< largest light gap of any section [m]
  double theta_of_max_rad = 0.0;  ///< where it is (the first such section)
  /// Arc of the whole ring (both halves for the half ring) where the face does not touch the
  /// bore at all (liner contact open, any gap), the sections' arcs summed [rad].
  double open_arc_rad = 0.0;
  /// The same where it fails to conform: light gap above kLightGapResolution_m [rad].
  double nonconforming_arc_rad = 0.0;
  /// Those stretches as [first, last] nonconforming section's theta [rad], in theta order
  /// over the modelled sections (the half ring's mirror images at -theta are not listed).
  std::vector<std::pair<double, double>> nonconforming_stretches_rad;
};

LightGapSummary summarise_light_gap(const RingModel& model, const RingPosition& p);

}  // namespace ringtwist::mesh
