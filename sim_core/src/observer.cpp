#include "marops/core/observer.hpp"

#include <cmath>
#include <limits>
#include <map>

#include "marops/core/csv_writer.hpp"
#include "marops/core/error.hpp"
#include "marops/core/execution.hpp"

namespace marops {

std::vector<std::string> expand_patterns(const System& system, const std::vector<std::string>& patterns) {
  std::vector<std::string> out;
  std::map<std::string, bool> seen;
  for (const auto& p : patterns) {
    std::vector<std::string> matched;
    if (p.find_first_of("*?") == std::string::npos) {
      system.resolve(p);  // throws with suggestions
      matched.push_back(p);
    } else {
      matched = system.match(p);
      if (matched.empty()) {
        std::vector<std::string> all = system.match("*");
        const auto close = closest_names(p, all);
        std::string hint;
        for (std::size_t i = 0; i < close.size(); ++i) hint += (i ? ", " : "") + close[i];
        throw_config("pattern '" + p + "' matches no variable" + (hint.empty() ? "" : " (close: " + hint + ")"));
      }
    }
    for (auto& m : matched) {
      if (!seen[m]) {
        seen[m] = true;
        out.push_back(std::move(m));
      }
    }
  }
  return out;
}

VariableReader::VariableReader(const System& system, const std::vector<std::string>& full_names) : names_(full_names) {
  std::map<std::pair<std::size_t, int>, std::size_t> group_of;
  for (std::size_t slot = 0; slot < names_.size(); ++slot) {
    const VariableHandle h = system.resolve(names_[slot]);
    const auto key = std::make_pair(h.instance, static_cast<int>(h.type));
    auto it = group_of.find(key);
    if (it == group_of.end()) {
      it = group_of.emplace(key, groups_.size()).first;
      groups_.push_back(Group{h.instance, h.type, {}, {}});
    }
    groups_[it->second].refs.push_back(h.reference);
    groups_[it->second].slots.push_back(slot);
  }
  std::size_t largest = 0;
  for (const auto& g : groups_) largest = std::max(largest, g.refs.size());
  real_buffer_.resize(largest);
  integer_buffer_.resize(largest);
  boolean_buffer_.resize(largest);
}

void VariableReader::read(const System& system, double* values) const {
  for (const auto& g : groups_) {
    const Component& c = system.component(g.instance);
    const std::size_t n = g.refs.size();
    switch (g.type) {
      case VariableType::real:
        c.get_real(g.refs.data(), n, real_buffer_.data());
        for (std::size_t i = 0; i < n; ++i) values[g.slots[i]] = real_buffer_[i];
        break;
      case VariableType::integer:
        c.get_integer(g.refs.data(), n, integer_buffer_.data());
        for (std::size_t i = 0; i < n; ++i) values[g.slots[i]] = static_cast<double>(integer_buffer_[i]);
        break;
      case VariableType::boolean: {
        // std::vector<char> as bool storage: read one at a time into a bool.
        for (std::size_t i = 0; i < n; ++i) {
          bool b = false;
          c.get_boolean(&g.refs[i], 1, &b);
          values[g.slots[i]] = b ? 1.0 : 0.0;
        }
        break;
      }
      case VariableType::string:
        for (std::size_t i = 0; i < n; ++i) values[g.slots[i]] = std::numeric_limits<double>::quiet_NaN();
        break;
    }
  }
}

// ---- recorder ----

Recorder::Recorder(std::unique_ptr<ResultWriter> writer, std::vector<std::string> patterns, int decimation)
    : writer_(std::move(writer)), patterns_(std::move(patterns)), decimation_(decimation) {
  if (decimation_ < 1) throw_config("recording decimation must be >= 1, got " + std::to_string(decimation_));
  if (!writer_) throw_usage("Recorder: no writer");
}

void Recorder::on_start(const Execution& execution) {
  reader_ = VariableReader(execution.system(), expand_patterns(execution.system(), patterns_));
  values_.assign(reader_.size(), 0.0);
  writer_->open(execution.system(), reader_.names());
  open_ = true;
  write_row(execution);
}

void Recorder::on_step(const Execution& execution) {
  if (execution.step_count() % decimation_ == 0) write_row(execution);
}

void Recorder::write_row(const Execution& execution) {
  reader_.read(execution.system(), values_.data());
  writer_->write_row(execution.time(), values_.data());
  ++rows_;
  if (rows_ % flush_every == 0) writer_->flush();
}

void Recorder::on_stop(const Execution&) {
  if (open_) writer_->flush();
}

CsvRecorder::CsvRecorder(std::string path, std::vector<std::string> patterns, int decimation)
    : Recorder(std::make_unique<CsvWriter>(std::move(path)), std::move(patterns), decimation) {}

// ---- last value ----

LastValueObserver::LastValueObserver(std::vector<std::string> patterns) : patterns_(std::move(patterns)) {}

void LastValueObserver::on_start(const Execution& execution) {
  reader_ = VariableReader(execution.system(), expand_patterns(execution.system(), patterns_));
  scratch_.assign(reader_.size(), 0.0);
  std::lock_guard<std::mutex> lock(mutex_);
  latest_.values.assign(reader_.size(), 0.0);
  reader_.read(execution.system(), latest_.values.data());
  latest_.time = execution.time();
  latest_.step = execution.step_count();
}

void LastValueObserver::on_step(const Execution& execution) {
  reader_.read(execution.system(), scratch_.data());
  std::lock_guard<std::mutex> lock(mutex_);
  std::copy(scratch_.begin(), scratch_.end(), latest_.values.begin());
  latest_.time = execution.time();
  latest_.step = execution.step_count();
}

std::shared_ptr<const LastValueObserver::Snapshot> LastValueObserver::latest() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return std::make_shared<const Snapshot>(latest_);
}

LastValueObserver::Snapshot LastValueObserver::snapshot() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return latest_;
}

double LastValueObserver::value(const std::string& full_name) const {
  const auto& names = reader_.names();
  std::lock_guard<std::mutex> lock(mutex_);
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == full_name) return latest_.values[i];
  }
  throw_usage("LastValueObserver: '" + full_name + "' is not observed");
}

}  // namespace marops
