#pragma once
// The line colours of every chart: Okabe & Ito's palette (2008), distinguishable with the
// common colour-vision deficiencies, black first. A panel with more curves than colours
// repeats them dashed, so no two curves of a panel look alike. VTK-free.
#include <array>
#include <cstddef>

namespace ringtwist::viz {

using Rgb = std::array<unsigned char, 3>;

inline constexpr std::array<Rgb, 8> kLinePalette = {{{0, 0, 0},
                                                     {213, 94, 0},     // vermillion
                                                     {0, 114, 178},    // blue
                                                     {0, 158, 115},    // bluish green
                                                     {230, 159, 0},    // orange
                                                     {204, 121, 167},  // reddish purple
                                                     {86, 180, 233},   // sky blue
                                                     {240, 228, 66}}};  // yellow

/// The k-th curve of a panel: its colour and whether it is dashed.
struct LineStyle {
  Rgb colour;
  bool dashed = false;
};
inline LineStyle line_style(std::size_t k) {
  return {kLinePalette[k % kLinePalette.size()], (k / kLinePalette.size()) % 2 == 1};
}

}  // namespace ringtwist::viz
