// The frame ring between the stepping thread and the network thread (frame_ring.hpp): order, the eventfd wake-up,
// drops when the consumer is a whole ring behind, and slots that keep their buffers.
#include "frame_ring.hpp"

#include <poll.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <thread>

namespace marops::server {
namespace {

bool readable(int fd) {
  pollfd p{fd, POLLIN, 0};
  return poll(&p, 1, 0) == 1;
}

TEST(FrameRing, FramesComeInOrderAndACommitWakesTheConsumer) {
  FrameRing ring(4);
  EXPECT_EQ(ring.front(), nullptr);
  EXPECT_FALSE(readable(ring.wake_fd()));
  for (int i = 1; i <= 3; ++i) {
    Frame* f = ring.begin_write();
    ASSERT_NE(f, nullptr);
    f->step = i;
    ring.commit();
  }
  EXPECT_TRUE(readable(ring.wake_fd()));
  std::uint64_t count = 0;
  ASSERT_EQ(read(ring.wake_fd(), &count, sizeof count), static_cast<ssize_t>(sizeof count));
  EXPECT_EQ(count, 3u);  // one per commit, summed by the eventfd
  for (int i = 1; i <= 3; ++i) {
    const Frame* f = ring.front();
    ASSERT_NE(f, nullptr);
    EXPECT_EQ(f->step, i);
    ring.pop();
  }
  EXPECT_EQ(ring.front(), nullptr);
  EXPECT_EQ(ring.dropped(), 0u);
}

TEST(FrameRing, AFullRingDropsInsteadOfWaiting) {
  FrameRing ring(2);
  for (int i = 0; i < 2; ++i) {
    ASSERT_NE(ring.begin_write(), nullptr);
    ring.commit();
  }
  EXPECT_EQ(ring.begin_write(), nullptr);  // the consumer holds both
  EXPECT_EQ(ring.dropped(), 1u);
  ring.pop();
  EXPECT_NE(ring.begin_write(), nullptr);  // one slot back
}

TEST(FrameRing, ReservedSlotsTakeAFrameWithoutGrowing) {
  FrameRing ring(3);
  ring.reserve(100);
  for (int i = 0; i < 6; ++i) {
    Frame* f = ring.begin_write();
    ASSERT_NE(f, nullptr);
    const double* before = f->values.data();
    const std::size_t capacity = f->values.capacity();
    f->values.resize(100);
    EXPECT_GE(capacity, 100u);
    EXPECT_EQ(f->values.data(), before);  // within the reserved capacity: the same buffer
    ring.commit();
    ring.pop();
  }
}

TEST(FrameRing, AProducerAndAConsumerThreadSeeEveryFrameOnce) {
  FrameRing ring(8);
  constexpr int frames = 20000;
  std::thread producer([&] {
    for (int i = 1; i <= frames;) {
      Frame* f = ring.begin_write();
      if (!f) continue;  // full: try again (the host would drop it instead)
      f->step = i++;
      f->values.assign(4, static_cast<double>(f->step));
      ring.commit();
    }
  });
  int expected = 1;
  while (expected <= frames) {
    const Frame* f = ring.front();
    if (!f) continue;
    ASSERT_EQ(f->step, expected);
    ASSERT_EQ(f->values.at(3), static_cast<double>(expected));
    ring.pop();
    ++expected;
  }
  producer.join();
}

}  // namespace
}  // namespace marops::server
