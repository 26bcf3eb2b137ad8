#pragma once
// The convergence of an optimisation: the objective of every evaluation (iterates and
// finite-difference points as dots) and the best iterate so far (a line), against the evaluation
// number, on a logarithmic objective axis when every value is positive (the seed's runs fall by
// one to six decades).
#include <string>
#include <vector>

#include "viz/image.hpp"

namespace ringtwist::viz {

struct ConvergenceSeries {
  std::vector<double> objective;  ///< per evaluation, in order
  std::vector<char> iterate;      ///< per evaluation: 1 if the optimiser's own point
  std::string title;
};

struct ConvergencePlotOptions {
  int width = 1200, height = 900;
};

/// Throws std::invalid_argument for no evaluations or sizes that disagree.
Image render_convergence(const ConvergenceSeries& s, const ConvergencePlotOptions& o = {});

}  // namespace ringtwist::viz
