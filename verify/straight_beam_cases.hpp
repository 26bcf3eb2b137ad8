#pragma once
// SPEC 6.1: straight beams with shear, each solved along the global x axis and again rotated
// arbitrarily in space (axis, reference vector and loads all rotated). One Timoshenko element
// per span is exact for end loads, so the tolerance is round-off.
#include <vector>

#include "verify/verification_case.hpp"

namespace ringtwist::verify {

/// Relative tolerance for answers the discrete model reproduces exactly (round-off of a
/// direct sparse solve on a well-conditioned system of a few hundred unknowns).
inline constexpr double kRoundOffTolerance = 1e-9;

std::vector<CaseResult> straight_beam_cases();

}  // namespace ringtwist::verify
