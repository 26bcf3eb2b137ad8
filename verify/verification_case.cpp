#include "verify/verification_case.hpp"

#include <cmath>

namespace ringtwist::verify {

CaseResult compare(std::string name, std::string quantity, double fe, double theory,
                   double tolerance, std::string reference) {
  CaseResult r;
  r.name = std::move(name);
  r.quantity = std::move(quantity);
  r.fe = fe;
  r.theory = theory;
  r.rel_error = theory != 0.0 ? std::abs(fe - theory) / std::abs(theory) : std::abs(fe);
  r.tolerance = tolerance;
  r.pass = std::isfinite(fe) && r.rel_error <= tolerance;
  r.reference = std::move(reference);
  return r;
}

}  // namespace ringtwist::verify
