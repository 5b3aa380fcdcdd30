#pragma once
// Compiled replacements for the hot operations of a SUNDIALS serial N_Vector (used by the core's CvodeIntegrator).
// The distribution's SUNDIALS library is built without optimization, so each element of CVODE's vector operations
// costs a dozen loads and stores; on the vessel's 67 states they were a third of a coupled run's instructions. The
// replacements do the same IEEE operations on every element in the same order (including the library's special cases
// of N_VLinearSum, which round differently, e.g. a (x + y) for a == b), so the integration is bit for bit the same
// (the pinned results hold); the fused operations (N_VLinearCombination, N_VScaleAddMulti) are the library's fallback
// loops of N_VScale and N_VLinearSum, compiled.
// Clones copy the operations table, so setting them on CVODE's template vector before CVodeInit covers every
// vector CVODE and its fixed-point solver make.
#include <nvector/nvector_serial.h>

namespace marops::detail {

void use_compiled_serial_vector_ops(N_Vector v);

}  // namespace marops::detail
