#pragma once
// Tick positions and texts of a chart axis: round numbers inside [lo, hi] (the axis spans its
// data exactly), at most max_ticks of them and at least two where the range allows. VTK-free.
#include <string>
#include <vector>

namespace ringtwist::viz {

struct Tick {
  double value = 0.0;
  std::string text;
};

/// Linear: steps of 1, 2, 2.5 or 5 times a power of ten. Log (lo > 0): 1-2-5 per decade over
/// up to three decades when they fit, else the decades inside the range (every n-th if too
/// many), else linear steps.
std::vector<Tick> axis_ticks(double lo, double hi, int max_ticks, bool log);

/// An axis by grid index (a graded grid drawn with every step alike): every k-th grid point,
/// from the first, at its index, labelled with its true value (4 significant digits); at most
/// max_ticks of them.
std::vector<Tick> index_axis_ticks(const std::vector<double>& grid, int max_ticks);

/// The range an axis gets for data in [lo, hi]: the data's own, widened only when it is a
/// single value (by 10 % of it, or 1 for zero).
void axis_range(double& lo, double& hi, bool log);

}  // namespace ringtwist::viz
