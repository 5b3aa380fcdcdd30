#include "marops/core/command.hpp"

namespace marops {

void CommandQueue::push(Command command) {
  std::lock_guard<std::mutex> lock(mutex_);
  pending_.push_back(std::move(command));
}

void CommandQueue::drain(std::vector<Command>& out) {
  out.clear();
  std::lock_guard<std::mutex> lock(mutex_);
  if (pending_.empty()) return;
  out.swap(pending_);  // pending_ takes out's (cleared) capacity
}

std::size_t CommandQueue::pending() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return pending_.size();
}

}  // namespace marops
