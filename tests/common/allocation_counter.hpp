#pragma once
// Counts calls of the global operator new (all forms but the aligned ones) in a test executable that links the
// marops_allocation_counter object library. Used to prove that a step allocates no heap memory once initialized.

namespace marops::testing {

// Heap allocations through operator new since the program started.
long heap_allocations();

}  // namespace marops::testing
