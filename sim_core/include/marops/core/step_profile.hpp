#pragma once
// Optional wall-clock split of the execution's steps (Execution::enable_profile): the time spent in each component's
// do_step, in the output-to-input transfer, in the observers (recording, run record) and in the rest of the step
// (commands and events). Off by default: a step then reads no clock. When on, each step reads the steady clock
// once per component and three more times (tens of nanoseconds each), and allocates nothing.
#include <chrono>
#include <cstdint>
#include <vector>

namespace marops {

struct StepProfile {
  std::vector<double> component_s;  // per instance, in system order
  double transfer_s = 0.0;
  double observers_s = 0.0;
  double commands_and_events_s = 0.0;
  std::int64_t steps = 0;  // steps timed

  double total_s() const {
    double sum = transfer_s + observers_s + commands_and_events_s;
    for (double c : component_s) sum += c;
    return sum;
  }
};

}  // namespace marops
