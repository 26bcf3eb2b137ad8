#pragma once
// An RGB image and its PNG file. This header and the functions declared in it need no VTK
// headers: the pictures' public interface is VTK-free, so the command line can load the
// renderer (VTK, OSMesa) only when a picture is asked for (viz/render_plugin.hpp).
#include <cstddef>
#include <string>
#include <vector>

namespace ringtwist::viz {

/// An RGB image, row 0 at the TOP (as in the PNG file).
struct Image {
  int width = 0, height = 0;
  std::vector<unsigned char> rgb;  ///< 3 bytes per pixel, row-major from the top

  [[nodiscard]] const unsigned char* pixel(int x, int y) const {
    return &rgb[3 * (static_cast<std::size_t>(y) * width + x)];
  }
  /// Number of distinct colours (a blank image has one).
  [[nodiscard]] std::size_t distinct_colours() const;
};

/// The image as the bytes of a PNG file. Throws std::runtime_error.
std::string encode_png(const Image& image);
/// Writes an image as PNG, atomically (temporary file, then rename). Throws std::runtime_error.
void write_png(const Image& image, const std::string& path);

/// Reads a PNG back (for tests and checks).
Image read_png(const std::string& path);

}  // namespace ringtwist::viz
