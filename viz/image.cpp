#include "viz/image.hpp"

#include <set>

namespace ringtwist::viz {

std::size_t Image::distinct_colours() const {
  std::set<unsigned int> c;
  for (std::size_t i = 0; i + 2 < rgb.size(); i += 3)
    c.insert((rgb[i] << 16) | (rgb[i + 1] << 8) | rgb[i + 2]);
  return c.size();
}

}  // namespace ringtwist::viz
