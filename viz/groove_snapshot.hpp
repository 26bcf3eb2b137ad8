#pragma once
// Pictures of ring cross-sections in their grooves (seed Fig. 82, 83, 88-93).
//
// One panel per (ring, angle around the ring): the section drawn true to shape with its rigid
// motion (centroid translation and twist, linearised) magnified by a factor printed on the
// image, the groove flanks drawn where the magnified side clearance puts them, the groove root
// and the liner. So a corner that touches a flank in the FE result touches it in the picture.
// Contacts are marked by kind (a corner on a flank, the face on the liner), a scale bar gives
// the magnified displacements in micrometres, the twist is printed no finer than the model
// resolves it (a corner moving by the contact tolerance, 10 nm), and every label is fitted
// inside its panel. Rings of a pack are rows, angles are columns.
#include <string>
#include <vector>

#include "mesh/cross_section.hpp"
#include "mesh/ring_case.hpp"
#include "mesh/ring_model.hpp"
#include "viz/image.hpp"
#include "viz/text_boxes.hpp"

namespace ringtwist::viz {

/// What a snapshot needs of one ring: its geometry and one FE position.
struct SnapshotRing {
  std::string name;
  mesh::CrossSection section;
  mesh::GrooveGeometry groove;
  double inner_radius_m = 0.0;   ///< radius of the section's r = 0 (inner face)
  double bottom_offset_m = 0.0;  ///< nominal height of the ring's bottom above the lower flank
  double bore_radius_m = 0.0;
  mesh::RingPosition position;
};

/// Builds it from a solved model (model.solve(...) or model.inserted()).
SnapshotRing snapshot_ring(const mesh::RingModel& model, const mesh::RingPosition& position,
                           std::string name = "");

struct SnapshotOptions {
  int width = 1200, height = 900;
  /// Angles around the ring [rad]; empty: 0, pi/2 and the section nearest the gap.
  std::vector<double> theta_rad;
  double magnification =
      0.0;            ///< 0: chosen so that the side clearance shows as 20 % of the ring height
  std::string title;  ///< e.g. "crank angle 97 deg"
};

/// Where things landed, for checking pictures: per panel (ring-major), the pixel rows (from the
/// top) of the lower and upper flank at the panel's centre column, and that column.
struct SnapshotLayout {
  struct Panel {
    int column_px = 0;
    int upper_flank_row_px = 0, lower_flank_row_px = 0;
    int ring_top_row_px = 0, ring_bottom_row_px = 0;  ///< of the drawn ring at the column
    double theta_rad = 0.0;
  };
  std::vector<Panel> panels;
  double magnification = 0.0;
  std::vector<TextBox> labels;  ///< every text of the picture
};

Image render_groove_snapshot(const std::vector<SnapshotRing>& rings, const SnapshotOptions& o,
                             SnapshotLayout* layout = nullptr);

}  // namespace ringtwist::viz
