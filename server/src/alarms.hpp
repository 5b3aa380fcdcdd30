#pragma once
// Alarms: an observer of the execution configured by scenario data (Scenario::alarms, docs/scenarios.md). After each
// step it measures every alarm (a value, its magnitude, or the distance between two points) and records a raise when
// the measure passes the threshold and a clear when it comes back past threshold -/+ hysteresis. The events of a
// step are taken by the simulation thread after the step (take_events) and published with the frame.
#include <cstdint>
#include <string>
#include <vector>

#include "marops/core/observer.hpp"
#include "marops/core/scenario_sections.hpp"

namespace marops::server {

struct AlarmEvent {
  std::string name;
  bool raised = false;  // false: cleared
  double t = 0.0;       // simulation time, s
  double value = 0.0;   // the measure, in the alarm's unit
  double threshold = 0.0;
  std::string message;
};

// The next state of one alarm (true: raised) given its measure; NaN keeps the state.
bool alarm_state(const AlarmSpec& spec, bool raised, double measure);

class AlarmMonitor : public Observer {
 public:
  // Throws Error(config) naming the alarm when its variable count does not fit its measure.
  explicit AlarmMonitor(std::vector<AlarmSpec> specs);
  void on_start(const Execution& execution) override;
  void on_step(const Execution& execution) override;
  // Moves the events recorded since the last call into out (cleared first).
  void take_events(std::vector<AlarmEvent>& out);
  const std::vector<AlarmSpec>& specs() const { return specs_; }

 private:
  std::vector<AlarmSpec> specs_;
  std::vector<std::size_t> first_;  // each alarm's first slot in values_
  std::vector<char> raised_;
  VariableReader reader_;
  std::vector<double> values_;
  std::vector<AlarmEvent> events_;
};

}  // namespace marops::server
