#pragma once
// Where a Recorder's rows go (docs/results.md): a format-neutral sink of one time series. The core writes CSV
// (CsvWriter); an upper layer may provide another format (the applications' HDF5 writer) behind the same interface, so
// the code that runs a scenario does not know the format. The Recorder decides what is recorded and when it is flushed.
#include <string>
#include <vector>

#include "marops/core/system.hpp"
#include "marops/core/time.hpp"

namespace marops {

class ResultWriter {
 public:
  virtual ~ResultWriter() = default;
  // Once, at the start: the system being recorded and the full names of the recorded variables (the columns, in the
  // order of every row). Throws Error(io) when the file cannot be created.
  virtual void open(const System& system, const std::vector<std::string>& columns) = 0;
  // One row: the time and one value per column. Called after open only; must not allocate once warmed up.
  virtual void write_row(time_ns time, const double* values) = 0;
  // Makes the rows written so far durable in the file (a run that fails later keeps them).
  virtual void flush() = 0;
  // The file written, for messages.
  virtual const std::string& path() const = 0;
};

}  // namespace marops
