#pragma once
// One row of the verification table: a quantity computed by the FE solver compared with an
// independent closed-form value, with the tolerance the discretisation justifies.
#include <string>
#include <vector>

namespace ringtwist::verify {

struct CaseResult {
  std::string name;      ///< the problem, e.g. "cantilever tip load (rotated)"
  std::string quantity;  ///< what is compared, with its unit
  double fe = 0.0;
  double theory = 0.0;
  double rel_error = 0.0;  ///< |fe - theory| / |theory|
  double tolerance = 0.0;  ///< allowed rel_error
  bool pass = false;
  std::string reference;  ///< where the theory value comes from (SPEC / seed / Roark)
};

/// Builds a result: rel_error = |fe - theory| / |theory| (absolute if theory == 0).
CaseResult compare(std::string name, std::string quantity, double fe, double theory,
                   double tolerance, std::string reference);

}  // namespace ringtwist::verify
