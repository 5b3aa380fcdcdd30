#include "frame_ring.hpp"

#include <sys/eventfd.h>
#include <unistd.h>

#include <cerrno>
#include <system_error>

namespace marops::server {

FrameRing::FrameRing(std::size_t slots) : slots_(slots < 2 ? 2 : slots) {
  wake_fd_ = eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC);
  if (wake_fd_ < 0) throw std::system_error(errno, std::generic_category(), "eventfd");
}

FrameRing::~FrameRing() {
  if (wake_fd_ >= 0) close(wake_fd_);
}

void FrameRing::reserve(std::size_t values) {
  const std::uint64_t head = head_.load(std::memory_order_relaxed);
  const std::uint64_t tail = tail_.load(std::memory_order_acquire);
  // Slots head .. tail + size - 1 are the producer's: published ones (tail .. head - 1) may be being read.
  for (std::uint64_t i = head; i < tail + slots_.size(); ++i) slots_[i % slots_.size()].values.reserve(values);
}

Frame* FrameRing::begin_write() {
  const std::uint64_t head = head_.load(std::memory_order_relaxed);
  if (head - tail_.load(std::memory_order_acquire) >= slots_.size()) {
    dropped_.fetch_add(1, std::memory_order_relaxed);
    return nullptr;
  }
  return &slots_[head % slots_.size()];
}

void FrameRing::commit() {
  head_.store(head_.load(std::memory_order_relaxed) + 1, std::memory_order_release);
  const std::uint64_t one = 1;
  // Cannot block (EFD_NONBLOCK); EAGAIN (the counter at its maximum) still leaves the consumer woken.
  [[maybe_unused]] const auto written = write(wake_fd_, &one, sizeof one);
}

const Frame* FrameRing::front() const {
  const std::uint64_t tail = tail_.load(std::memory_order_relaxed);
  if (tail == head_.load(std::memory_order_acquire)) return nullptr;
  return &slots_[tail % slots_.size()];
}

void FrameRing::pop() { tail_.store(tail_.load(std::memory_order_relaxed) + 1, std::memory_order_release); }

}  // namespace marops::server
