#pragma once
// Numbers printed no finer than the model resolves them: a twist of -2.7e-9 rad is the solver's
// round-off, not a result, and reads "0". VTK-free.
#include <string>

namespace ringtwist::viz {

/// v with at most `significant` significant digits and no digit below `resolution` (> 0);
/// "0" when |v| < resolution / 2. E.g. (-5.6612, 0.003, 3) -> "-5.66", (-1.4e-4, 0.003, 3) -> "0",
/// (1234.5, 0.003, 3) -> "1230" (as %g would, but never in exponent form).
std::string resolved_text(double v, double resolution, int significant = 3);

}  // namespace ringtwist::viz
