#pragma once
// Timed scenario events, applied at step boundaries: set a value at a time, or ramp it linearly from its value at the
// ramp's start to a target over an interval. An event at time t is applied before the step that starts at t.
#include <string>

#include "marops/core/system.hpp"
#include "marops/core/time.hpp"

namespace marops {

struct TimedEvent {
  enum class Kind { set, ramp };
  Kind kind = Kind::set;
  std::string variable;  // "instance.variable" (a parameter marked tunable or an input)
  time_ns time = 0;
  time_ns duration = 0;  // ramp only (> 0)
  double value = 0.0;    // set value or ramp target; booleans 0/1
  std::string origin;    // for messages
};

}  // namespace marops
