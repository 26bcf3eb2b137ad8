#pragma once
// A 3D view of the whole ring coloured by twist angle: the cross-section swept around the
// ring (the half-ring result mirrored to the other half), true to scale, with a colour bar.
#include "viz/groove_snapshot.hpp"

namespace ringtwist::viz {

struct RingViewOptions {
  int width = 1200, height = 900;
  std::string title;
};

struct RingViewInfo {
  double twist_min_rad = 0.0, twist_max_rad = 0.0;  ///< the colour bar's range (= data range)
};

Image render_ring_3d(const SnapshotRing& ring, const RingViewOptions& o,
                     RingViewInfo* info = nullptr);

}  // namespace ringtwist::viz
