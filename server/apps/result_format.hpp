#pragma once
// The formats of result files (docs/results.md): CSV (the default) and HDF5 (when this marops was built with it).
// `marops run` and `marops sweep` choose with --format; the code that runs a scenario gets a ResultWriter from here
// and does not know the format.
#include <cstdint>
#include <memory>
#include <string>

#include "marops/core/result_writer.hpp"
#include "result_table.hpp"

namespace marops::app {

enum class ResultFormat { csv, hdf5 };

// Whether this marops was built with HDF5 (libhdf5-dev found by CMake).
bool hdf5_available();

// "csv" or "hdf5"; throws Error(usage) naming the option for anything else, and for "hdf5" when the build has none.
ResultFormat result_format(const std::string& text, const std::string& option = "--format");

// The file of a run's results in its folder: results.csv or results.h5.
const char* results_file(ResultFormat format);

// What a run's file says about the run besides its rows (HDF5 file attributes; CSV has no place for it).
struct RunInfo {
  std::string scenario;       // the scenario's name
  std::string scenario_file;  // as given on the command line
  std::uint64_t seed = 0;
  double start_s = 0, stop_s = 0;  // the run's start and planned stop time
};

// The writer of a run's results file at path.
std::unique_ptr<ResultWriter> result_writer(ResultFormat format, const std::string& path, const RunInfo& info);

// Writes a table (sweep.h5) as HDF5; refused (Error usage) when this marops was built without HDF5.
void write_hdf5_table(const std::string& path, const ResultTable& table);

}  // namespace marops::app
