#pragma once
// Optimised kernels for SUNDIALS's serial N_Vector.
//
// Debian 12's SUNDIALS 6.4.1 is built without optimisation: its serial vector kernels keep every
// loop variable on the stack, about 10 cycles per element for a weighted norm. CVODE calls them
// many times per step on the ring pack's short state (~40 components), and they were a quarter
// of a cycle's time. These are the same operations, compiled with the project's flags, installed
// into a vector's operation table; clones (every vector CVODE makes from the template) inherit
// them. Each gives the same bits as SUNDIALS's (the same arithmetic in the same order: its special
// cases of a linear sum, one accumulator for the reductions), so a cycle's results do not change
// at all (tested). The fused operations stay unset, as in SUNDIALS's default serial vector:
// CVODE then composes them from these.
#include <nvector/nvector_serial.h>

namespace ringtwist::ringgas {

/// Replaces the serial vector v's standard and local-reduction operations by the
/// optimised ones. v must be a serial vector (N_VNew_Serial).
void install_fast_serial_ops(N_Vector v);

}  // namespace ringtwist::ringgas
