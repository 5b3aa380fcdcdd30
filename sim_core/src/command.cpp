#include "marops/core/command.hpp"

namespace marops {

void CommandInbox::push(Command command) {
  std::lock_guard<std::mutex> lock(mutex_);
  pending_.push_back(std::move(command));
}

bool CommandInbox::push(std::uint64_t generation, std::vector<Command>& commands) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (generation != generation_) return false;
  for (auto& c : commands) pending_.push_back(std::move(c));
  return true;
}

void CommandInbox::open(std::uint64_t generation) {
  std::lock_guard<std::mutex> lock(mutex_);
  generation_ = generation;
  pending_.clear();
}

std::uint64_t CommandInbox::generation() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return generation_;
}

void CommandInbox::drain(std::vector<Command>& out) {
  out.clear();
  std::lock_guard<std::mutex> lock(mutex_);
  if (pending_.empty()) return;
  out.swap(pending_);  // pending_ takes out's (cleared) capacity
}

bool CommandInbox::try_drain(std::vector<Command>& out) {
  out.clear();
  std::unique_lock<std::mutex> lock(mutex_, std::try_to_lock);
  if (!lock.owns_lock()) {
    contended_.fetch_add(1, std::memory_order_relaxed);
    return false;
  }
  if (!pending_.empty()) out.swap(pending_);
  return true;
}

std::size_t CommandInbox::pending() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return pending_.size();
}

}  // namespace marops
