#pragma once
// Commands into a running execution, and the one thread-safe inbox that carries them. Any thread may push; the
// simulation thread drains the inbox at each step boundary (Execution::step) without waiting for the lock, so a
// command takes effect at the next step (or the one after, when the drain met a push in progress). The inbox is tagged with a generation (the server's scenario generation): a push validated against another
// generation is refused, so a set-point checked against one scenario never reaches the next.
#include <atomic>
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

class CommandInbox {
 public:
  // Queues commands for the current generation.
  void push(Command command);
  // Queues all of them, or none (returns false) when generation is not the current one.
  bool push(std::uint64_t generation, std::vector<Command>& commands);
  // Starts a new generation: pending commands are dropped, later pushes tagged with an older one are refused.
  void open(std::uint64_t generation);
  std::uint64_t generation() const;
  // Moves every pending command into out (cleared first); out's capacity is reused, so a drain with nothing pending
  // allocates nothing.
  void drain(std::vector<Command>& out);
  // The same without waiting: when another thread holds the lock (a push in progress) nothing is taken, the call is
  // counted in contended_drains() and returns false; the commands are taken by a later drain. The stepping thread
  // drains this way, so it never waits for a pushing thread.
  bool try_drain(std::vector<Command>& out);
  std::int64_t contended_drains() const { return contended_.load(std::memory_order_relaxed); }
  std::size_t pending() const;

 private:
  mutable std::mutex mutex_;
  std::uint64_t generation_ = 0;
  std::vector<Command> pending_;
  std::atomic<std::int64_t> contended_{0};
};

}  // namespace marops
