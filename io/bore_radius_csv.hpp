#pragma once
// A measured bore: its radius's deviation from round per angle, as CSV (docs/case_files.md):
//   angle_deg,radius_deviation_um
//   0,1.5
//   ...
//   360,1.5
// angle_deg is the ring's theta (0 opposite the end gap, 180 at the gap), from 0 to 360 and
// strictly increasing, the 360 row repeating the 0 row; radius_deviation_um is the bore radius
// minus D/2, positive where the bore recedes from the ring. '#' starts a comment.
#include <string>

#include "mesh/bore_distortion.hpp"

namespace ringtwist::io {

/// Reads the table into d.measured_* (SI). Throws std::runtime_error naming FILE:LINE for a
/// missing or wrong header, a row that is not two finite numbers, angles outside [0, 360] or
/// not increasing, a deviation beyond mesh::kMaxBoreDeviation_m, fewer than 3 rows, a file
/// that is not regular or exceeds 8 MB, a table
/// not running from 0 to 360 deg or whose 360 row does not repeat its 0 row.
void read_bore_radius_csv(const std::string& file, mesh::BoreDistortion& d);

}  // namespace ringtwist::io
