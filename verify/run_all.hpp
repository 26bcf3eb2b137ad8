#pragma once
// All closed-form verification problems of SPEC 6.1-6.5, in table order.
#include <vector>

#include "verify/verification_case.hpp"

namespace ringtwist::verify {

std::vector<CaseResult> run_all_cases();

}  // namespace ringtwist::verify
