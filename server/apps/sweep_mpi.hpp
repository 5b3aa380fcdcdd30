#pragma once
// `mpirun -n N marops sweep SWEEP.json --mpi` (docs/campaigns.md): the one place of the project that speaks MPI. Rank 0
// hands the cases out one at a time as ranks ask for work and runs cases itself on a second thread; every other rank
// runs the cases it is given and sends back their statistics (and, with --keep-runs, the bytes of their time series).
// Rank 0 writes what a local run writes, byte for byte. Built when CMake finds MPI (MAROPS_WITH_MPI, on by default).
#include <string>

#include "result_format.hpp"

namespace marops::app {

// Whether this marops was built with MPI.
bool mpi_available();

// Runs the sweep across the MPI job; every rank calls it. Returns the exit code (rank 0: 1 when a case failed).
// Throws Error(usage) when marops was built without MPI. Rank 0 writes the statistics in format.
int run_sweep_mpi(const std::string& path, const std::string& out_dir, bool quiet, bool keep_runs,
                  ResultFormat format = ResultFormat::csv);

}  // namespace marops::app
