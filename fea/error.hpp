#pragma once
// Exceptions thrown by the FE solver. Each carries a message meant for the user: it names
// the node, element, DOF or spring involved and, for bad input, the allowed range.
#include <stdexcept>
#include <string>

namespace ringtwist::fea {

/// Invalid model input (a non-positive modulus, a zero-length element, ...).
class ModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The model (with its current set of restraints and springs) is a mechanism: some rigid-body
/// motion is not restrained. The message names the free motion.
class MechanismError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The compression-only active-set iteration did not converge (cycling or iteration cap).
class ContactError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The sparse factorisation or solve failed for a numerical reason.
class SolverError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace ringtwist::fea
