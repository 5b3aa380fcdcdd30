#pragma once
// The frames the stepping thread publishes to the network thread, without allocating or taking a lock per step: a
// fixed ring of frame slots with one producer (the stepping thread) and one consumer (the network thread), and an
// eventfd that wakes the consumer. A slot's buffers are kept from frame to frame, so once a slot has carried a frame
// of the current scenario's size, writing the next one into it allocates nothing. When the consumer is a whole ring
// behind, the producer drops the frame (counted) instead of waiting.
#include <atomic>
#include <cstdint>
#include <memory>
#include <vector>

#include "alarms.hpp"
#include "marops/core/time.hpp"

namespace marops::server {

// One step's publication: all catalogue values (in catalogue order) and the alarms raised or cleared since the last
// published frame.
struct Frame {
  std::uint64_t generation = 0;
  time_ns time = 0;
  std::int64_t step = 0;
  std::vector<double> values;
  std::vector<AlarmEvent> alarms;
};

class FrameRing {
 public:
  explicit FrameRing(std::size_t slots = 256);  // throws std::system_error when no eventfd can be made
  ~FrameRing();
  FrameRing(const FrameRing&) = delete;
  FrameRing& operator=(const FrameRing&) = delete;

  // ---- producer (one thread) ----
  // Reserves room for `values` values in every slot the consumer does not hold (call at a scenario load).
  void reserve(std::size_t values);
  // The next free slot to fill, or nullptr when all are published and not yet consumed (the frame is then dropped).
  Frame* begin_write();
  // Publishes the slot begin_write returned and wakes the consumer.
  void commit();

  // ---- consumer (one thread) ----
  // The oldest published frame, or nullptr; it stays valid until pop().
  const Frame* front() const;
  void pop();
  // Readable (an 8-byte counter) after a commit; the consumer reads it, then takes every frame with front()/pop().
  int wake_fd() const { return wake_fd_; }

  std::uint64_t dropped() const { return dropped_.load(std::memory_order_relaxed); }

 private:
  std::vector<Frame> slots_;
  std::atomic<std::uint64_t> head_{0};  // next slot to write (producer)
  std::atomic<std::uint64_t> tail_{0};  // next slot to read (consumer)
  std::atomic<std::uint64_t> dropped_{0};
  int wake_fd_ = -1;
};

}  // namespace marops::server
