#include "hdf5_run_writer.hpp"

#include "marops/core/observer.hpp"
#include "marops/core/version.hpp"

namespace marops::app::hdf5 {

RunWriter::RunWriter(std::string path, RunInfo info) : path_(std::move(path)), info_(std::move(info)) {}

RunWriter::~RunWriter() {
  try {
    if (file_.valid()) flush();
  } catch (...) {
    // A destructor does not throw; the rows flushed before are in the file.
  }
}

void RunWriter::open(const System& system, const std::vector<std::string>& columns) {
  file_ = create_file(path_);
  const hid_t f = file_.get();
  attribute(f, "format", std::string("marops.results.v1"), path_);
  attribute(f, "scenario", info_.scenario, path_);
  attribute(f, "scenario_file", info_.scenario_file, path_);
  attribute(f, "seed", info_.seed, path_);
  attribute(f, "marops_version", std::string(version_string), path_);
  attribute(f, "start_time_s", info_.start_s, path_);
  attribute(f, "stop_time_s", info_.stop_s, path_);
  attribute(f, "columns", columns, path_);
  block_rows_ = static_cast<std::size_t>(Recorder::flush_every);
  const auto chunk = static_cast<hsize_t>(block_rows_);
  time_ = create_extendible(f, "time", chunk, path_);
  attribute(time_.get(), "unit", std::string("s"), path_);
  attribute(time_.get(), "description", std::string("simulated time of the row (the time column of results.csv)"), path_);
  const Handle group = create_group(f, "variables", path_);
  datasets_.clear();
  for (const auto& name : columns) {
    const VariableDescription& v = system.variable(system.resolve(name));
    Handle d = create_extendible(group.get(), dataset_name(name), chunk, path_);
    attribute(d.get(), "name", name, path_);
    attribute(d.get(), "unit", v.unit, path_);
    attribute(d.get(), "description", v.description, path_);
    attribute(d.get(), "causality", std::string(to_string(v.causality)), path_);
    attribute(d.get(), "variability", std::string(to_string(v.variability)), path_);
    attribute(d.get(), "type", std::string(to_string(v.type)), path_);
    datasets_.push_back(std::move(d));
  }
  block_.assign((columns.size() + 1) * block_rows_, 0.0);
  pending_ = 0;
  written_ = 0;
  check(H5Fflush(f, H5F_SCOPE_GLOBAL), "flushing", path_);
}

void RunWriter::write_row(time_ns time, const double* values) {
  if (pending_ == block_rows_) write_block();
  block_[pending_] = to_seconds(time);
  for (std::size_t c = 0; c < datasets_.size(); ++c) block_[(c + 1) * block_rows_ + pending_] = values[c];
  ++pending_;
}

void RunWriter::write_block() {
  if (pending_ == 0) return;
  const auto n = static_cast<hsize_t>(pending_);
  append(time_.get(), written_, block_.data(), n, path_);
  for (std::size_t c = 0; c < datasets_.size(); ++c) {
    append(datasets_[c].get(), written_, block_.data() + (c + 1) * block_rows_, n, path_);
  }
  written_ += n;
  pending_ = 0;
}

void RunWriter::flush() {
  if (!file_.valid()) return;
  write_block();
  check(H5Fflush(file_.get(), H5F_SCOPE_GLOBAL), "flushing", path_);
}

}  // namespace marops::app::hdf5
