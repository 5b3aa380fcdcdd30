#include "alarms.hpp"

#include <cmath>

#include "marops/core/error.hpp"
#include "marops/core/execution.hpp"

namespace marops::server {

bool alarm_state(const AlarmSpec& spec, bool raised, double measure) {
  if (std::isnan(measure)) return raised;
  const bool above = spec.condition == AlarmSpec::Condition::above;
  if (!raised) return above ? measure > spec.threshold : measure < spec.threshold;
  return above ? !(measure < spec.threshold - spec.hysteresis) : !(measure > spec.threshold + spec.hysteresis);
}

AlarmMonitor::AlarmMonitor(std::vector<AlarmSpec> specs) : specs_(std::move(specs)) {
  std::size_t slot = 0;
  for (const auto& s : specs_) {
    const std::size_t needed = s.measure == AlarmSpec::Measure::distance ? 4 : 1;
    if (s.variables.size() != needed) {
      throw_config("alarm '" + s.name + "': its measure needs " + std::to_string(needed) + " variable(s), got " +
                   std::to_string(s.variables.size()));
    }
    first_.push_back(slot);
    slot += needed;
  }
  raised_.assign(specs_.size(), 0);
}

void AlarmMonitor::on_start(const Execution& execution) {
  std::vector<std::string> names;
  for (const auto& s : specs_) names.insert(names.end(), s.variables.begin(), s.variables.end());
  reader_ = VariableReader(execution.system(), names);
  values_.assign(names.size(), 0.0);
  events_.reserve(specs_.size());
}

void AlarmMonitor::on_step(const Execution& execution) {
  reader_.read(execution.system(), values_.data());
  for (std::size_t a = 0; a < specs_.size(); ++a) {
    const AlarmSpec& s = specs_[a];
    const double* v = values_.data() + first_[a];
    double measure = v[0];
    if (s.measure == AlarmSpec::Measure::abs) measure = std::fabs(v[0]);
    if (s.measure == AlarmSpec::Measure::distance) measure = std::hypot(v[0] - v[2], v[1] - v[3]);
    const bool next = alarm_state(s, raised_[a] != 0, measure);
    if (next == (raised_[a] != 0)) continue;
    raised_[a] = next ? 1 : 0;
    events_.push_back(AlarmEvent{s.name, next, to_seconds(execution.time()), measure, s.threshold, s.message});
  }
}

void AlarmMonitor::take_events(std::vector<AlarmEvent>& out) {
  out.clear();
  out.swap(events_);
}

}  // namespace marops::server
