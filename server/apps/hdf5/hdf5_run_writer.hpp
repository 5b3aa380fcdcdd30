#pragma once
// results.h5 (docs/results.md): a run's recorded variables as HDF5, written as the run goes. /time (float64, s) and one
// float64 dataset per variable under /variables, each chunked and extendible; rows are kept in a block of
// Recorder::flush_every rows and written, with the file flushed, at every flush of the Recorder (the same points as
// results.csv), so a run that fails keeps every row flushed before the failure, and the destructor writes the rest.
#include <memory>
#include <string>
#include <vector>

#include "hdf5_file.hpp"
#include "marops/core/result_writer.hpp"
#include "result_format.hpp"

namespace marops::app::hdf5 {

class RunWriter : public ResultWriter {
 public:
  RunWriter(std::string path, RunInfo info);
  ~RunWriter() override;
  RunWriter(const RunWriter&) = delete;
  RunWriter& operator=(const RunWriter&) = delete;
  void open(const System& system, const std::vector<std::string>& columns) override;
  void write_row(time_ns time, const double* values) override;  // copies into the block: allocates nothing
  void flush() override;
  const std::string& path() const override { return path_; }

 private:
  void write_block();
  std::string path_;
  RunInfo info_;
  Handle file_;
  Handle time_;
  std::vector<Handle> datasets_;
  std::size_t block_rows_ = 0;
  std::vector<double> block_;  // per dataset (time first) block_rows_ values
  std::size_t pending_ = 0;    // rows in the block
  hsize_t written_ = 0;        // rows in the file
};

}  // namespace marops::app::hdf5
