#pragma once
// Commands into a running execution, and the thread-safe queue that carries them. Any thread may push; the simulation
// thread drains the queue at each step boundary (Execution::step), so a command takes effect at the next step.
#include <cstdint>
#include <mutex>
#include <string>
#include <vector>

#include "marops/core/system.hpp"
#include "marops/core/time.hpp"

namespace marops {

struct Command {
  std::string variable;  // "instance.variable", kept for the command log and messages
  VariableHandle target;  // resolved by the sender (System::resolve)
  double real_value = 0.0;         // real, and integer/boolean as a number
  std::string string_value;        // string variables
  std::string source;              // who sent it (client id), for the log
  std::int64_t received_wall_ns = 0;
};

class CommandQueue {
 public:
  void push(Command command);
  // Moves every pending command into out (cleared first); out's capacity is reused, so a drain with nothing pending
  // allocates nothing.
  void drain(std::vector<Command>& out);
  std::size_t pending() const;

 private:
  mutable std::mutex mutex_;
  std::vector<Command> pending_;
};

}  // namespace marops
