#pragma once
// Observers read a running execution after each step: a recorder (CSV or another ResultWriter) and a last-value snapshot. They are the only doors
// out of a running simulation (commands are the only door in).
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "marops/core/result_writer.hpp"
#include "marops/core/system.hpp"
#include "marops/core/time.hpp"

namespace marops {

class Execution;

class Observer {
 public:
  virtual ~Observer() = default;
  virtual void on_start(const Execution& execution) = 0;  // after initialize, at the start time
  virtual void on_step(const Execution& execution) = 0;   // after each base step (time() is the new time)
  virtual void on_stop(const Execution& /*execution*/) {}
};

// Reads a fixed list of variables efficiently (batched per instance). Used by the recorder and the telemetry.
class VariableReader {
 public:
  VariableReader() = default;
  VariableReader(const System& system, const std::vector<std::string>& full_names);
  // Reads every variable as double (integers and booleans converted; strings read as NaN). Does not allocate.
  void read(const System& system, double* values) const;
  const std::vector<std::string>& names() const { return names_; }
  std::size_t size() const { return names_.size(); }

 private:
  struct Group {
    std::size_t instance;
    VariableType type;
    std::vector<value_ref> refs;
    std::vector<std::size_t> slots;  // position in the output
  };
  std::vector<std::string> names_;
  std::vector<Group> groups_;
  mutable std::vector<double> real_buffer_;
  mutable std::vector<std::int64_t> integer_buffer_;
  mutable std::vector<char> boolean_buffer_;
};

// Expands names and glob patterns (* and ?) against the system; throws Error(config) for a pattern that matches
// nothing, listing close names.
std::vector<std::string> expand_patterns(const System& system, const std::vector<std::string>& patterns);

// Records the variables matched by the patterns into a ResultWriter (result_writer.hpp): the initial row at on_start,
// then a row every `decimation` steps. Rows are flushed every flush_every rows and at on_stop, so an error keeps what
// was written, whatever the format.
class Recorder : public Observer {
 public:
  static constexpr std::int64_t flush_every = 1024;
  Recorder(std::unique_ptr<ResultWriter> writer, std::vector<std::string> patterns, int decimation = 1);
  void on_start(const Execution& execution) override;
  void on_step(const Execution& execution) override;
  void on_stop(const Execution& execution) override;
  const std::vector<std::string>& columns() const { return reader_.names(); }
  std::int64_t rows_written() const { return rows_; }
  const std::string& path() const { return writer_->path(); }

 private:
  void write_row(const Execution& execution);
  std::unique_ptr<ResultWriter> writer_;
  std::vector<std::string> patterns_;
  int decimation_;
  VariableReader reader_;
  std::vector<double> values_;
  bool open_ = false;
  std::int64_t rows_ = 0;
};

// The recorder of results.csv: `time` then one column per variable (full names in the header), every `decimation`
// steps, with round-trip exact numbers (CsvWriter).
class CsvRecorder : public Recorder {
 public:
  CsvRecorder(std::string path, std::vector<std::string> patterns, int decimation = 1);
};

// Keeps the latest values of selected variables: the one place a running simulation publishes its values to other
// threads. latest() and value() may be called from any thread.
class LastValueObserver : public Observer {
 public:
  explicit LastValueObserver(std::vector<std::string> patterns);
  void on_start(const Execution& execution) override;
  void on_step(const Execution& execution) override;  // copies into a buffer kept from on_start: allocates nothing
  struct Snapshot {
    time_ns time = 0;
    std::int64_t step = 0;
    std::vector<double> values;  // in the order of names()
  };
  // The variables observed (full names); fixed once started.
  const std::vector<std::string>& names() const { return reader_.names(); }
  // An immutable copy of the latest values (one allocation, made by the caller's thread).
  std::shared_ptr<const Snapshot> latest() const;
  Snapshot snapshot() const;
  double value(const std::string& full_name) const;  // throws Error(usage) if not observed

 private:
  std::vector<std::string> patterns_;
  VariableReader reader_;
  std::vector<double> scratch_;
  mutable std::mutex mutex_;
  Snapshot latest_;
};

}  // namespace marops
