#pragma once
// Pictures put together: images side by side in one (the seed's maps of the initial and the
// optimised ring pack, Fig. 97-116, compared on one page).
#include <vector>

#include "viz/image.hpp"

namespace ringtwist::viz {

/// The images left to right, top-aligned, on white where one is shorter. Throws
/// std::invalid_argument for no images or an image whose pixels do not match its size.
Image side_by_side(const std::vector<Image>& images);

}  // namespace ringtwist::viz
