#include "verify/run_all.hpp"

#include "verify/ring_cases.hpp"
#include "verify/straight_beam_cases.hpp"

namespace ringtwist::verify {

std::vector<CaseResult> run_all_cases() {
  std::vector<CaseResult> all = straight_beam_cases();
  for (CaseResult& r : ring_cases()) all.push_back(std::move(r));
  return all;
}

}  // namespace ringtwist::verify
