#pragma once
// light_gap.csv: the radial light gap between a ring's face and its bore per section,
//   theta_deg,bore_deviation_um,light_gap_um,liner_contact
// (liner_contact 1 where the face touches). From a solved position, or from the seated state
// stored with the area matrices.
#include <string>
#include <vector>

#include "mesh/ring_model.hpp"

namespace ringtwist::io {

std::string light_gap_csv(const std::vector<double>& theta_rad,
                          const std::vector<double>& bore_deviation_m,
                          const std::vector<double>& light_gap_m);

std::string light_gap_csv(const mesh::RingPosition& p);

}  // namespace ringtwist::io
