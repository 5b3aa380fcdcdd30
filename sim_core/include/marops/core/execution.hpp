#pragma once
// The execution drives a built System with a fixed base step (Jacobi master):
//   1. drain the command inbox and apply the commands (applied_commands() lists them until the next step),
//   2. apply due timed events,
//   3. step every due component (step multiple divides the step count) from the same input snapshot,
//   4. transfer outputs to connected inputs (factor * value + offset), batched per component,
//   5. advance time and run the observers.
// Results do not depend on component order. Once initialized, step() allocates no heap memory when no command is
// pending (a test counts it). A component failure puts the execution in the failed state with the message kept.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "marops/core/command.hpp"
#include "marops/core/event.hpp"
#include "marops/core/observer.hpp"
#include "marops/core/pacer.hpp"
#include "marops/core/step_profile.hpp"
#include "marops/core/system.hpp"

namespace marops {

class Execution {
 public:
  Execution(std::unique_ptr<System> system, time_ns base_step, time_ns start_time = 0);

  // Validates events against the system (throws Error(config)). Call before initialize().
  void add_event(const TimedEvent& event);
  void add_observer(std::shared_ptr<Observer> observer);
  // Takes commands from this inbox (shared with other threads, e.g. a server's) instead of its own. Before initialize().
  void use_inbox(std::shared_ptr<CommandInbox> inbox);

  // Initializes every component, transfers initial outputs, starts the observers.
  void initialize();
  // One base step. Throws Error (model/solver) on a component failure; the execution is then failed().
  void step();
  // Steps until time() >= stop_time. progress(fraction) is called about every 1 % when given. With a pacer, each step
  // is paced. Observers' on_stop runs at the end and on failure (results written so far are kept).
  void run_until(time_ns stop_time, RealTimePacer* pacer = nullptr,
                 const std::function<void(double)>& progress = {});
  void terminate();  // terminates components and stops observers (idempotent)

  time_ns time() const { return time_; }
  time_ns start_time() const { return start_time_; }
  time_ns base_step() const { return base_step_; }
  std::int64_t step_count() const { return step_count_; }
  bool initialized() const { return initialized_; }
  bool failed() const { return failed_; }
  const std::string& failure_message() const { return failure_message_; }

  System& system() { return *system_; }
  const System& system() const { return *system_; }
  CommandInbox& commands() { return *inbox_; }
  // The commands applied at the start of the last step (step number step_count() - 1 after it, step_count() when the
  // step failed), in application order. Observers read them (the command log is one).
  const std::vector<Command>& applied_commands() const { return drained_; }

  // Direct access for the simulation thread (and tests). A set on a connected input is refused (Error config).
  double get_real(const VariableHandle& h) const;
  void set_value(const VariableHandle& h, double value, const std::string& text_value = {});
  // True when the variable is an input that a connection drives.
  bool is_connected_input(const VariableHandle& h) const;

  // Time each step's parts from now on (step_profile.hpp; `marops run --profile`). Any time, also before initialize.
  void enable_profile();
  bool profiling() const { return profiling_; }
  const StepProfile& profile() const { return profile_; }

 private:
  void apply_commands();
  void apply_events();
  void transfer(bool all_sources);
  void prepare_transfer();
  void stop_observers();

  std::unique_ptr<System> system_;
  time_ns base_step_;
  time_ns start_time_;
  time_ns time_;
  std::int64_t step_count_ = 0;
  bool initialized_ = false;
  bool failed_ = false;
  bool observers_stopped_ = false;
  bool terminated_ = false;
  bool profiling_ = false;
  StepProfile profile_;
  std::string failure_message_;

  std::shared_ptr<CommandInbox> inbox_;
  std::vector<Command> drained_;

  struct EventState {
    TimedEvent event;
    VariableHandle target;
    double ramp_start_value = 0.0;
    bool started = false;
    bool done = false;
  };
  std::vector<EventState> events_;
  std::vector<std::shared_ptr<Observer>> observers_;

  // Transfer plan, built once at initialize(), per type real and integer/boolean.
  struct SourceGroup {
    std::size_t instance;
    VariableType type;
    std::vector<value_ref> refs;
    std::size_t buffer_offset;
  };
  struct TargetGroup {
    std::size_t instance;
    VariableType type;
    std::vector<value_ref> refs;
    std::vector<std::size_t> source_slots;
    std::vector<double> factors, offsets;
  };
  std::vector<SourceGroup> sources_;
  std::vector<TargetGroup> targets_;
  std::vector<double> source_values_;
  std::vector<double> target_values_;
  std::vector<std::int64_t> integer_scratch_;
  std::vector<char> boolean_scratch_;
  std::vector<char> stepped_;  // per instance, this step
  std::vector<std::vector<std::vector<char>>> connected_;  // [instance][type] -> by ref
};

}  // namespace marops
