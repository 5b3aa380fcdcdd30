// The server's stepping loop, running and paced, allocates nothing per step once a scenario is loaded (counted by
// tests/common/allocation_counter): the step, the run record's observers, the frame written into the ring, the
// pacer's wait and the request check. A consumer thread stands in for the network thread and takes every frame.
#include <poll.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <thread>

#include "allocation_counter.hpp"
#include "sim_host.hpp"

namespace marops::server {
namespace {

TEST(HostAllocation, RunningStepLoopAllocatesNothingPerStep) {
  const auto runs = std::filesystem::temp_directory_path() / "marops_host_alloc_runs";
  std::filesystem::remove_all(runs);
  HostOptions o;
  o.scenarios_dir = std::string(MAROPS_SOURCE_DIR) + "/tests/server/data";
  o.runs_dir = runs.string();  // with the run record: results.csv and the command log are observers of the step
  o.rtf = 100.0;               // 0.01 s steps every 100 us of wall time
  o.spin = std::chrono::microseconds(20);
  SimulationHost host(o);
  host.load_initial(o.scenarios_dir + "/server_test.json");

  std::atomic<bool> done{false};
  std::atomic<std::int64_t> frames{0}, last_step{0};
  std::atomic<bool> gap{false};
  std::thread consumer([&] {
    FrameRing& ring = host.frames();
    pollfd p{ring.wake_fd(), POLLIN, 0};
    std::uint64_t count = 0;
    while (!done.load()) {
      if (poll(&p, 1, 10) <= 0) continue;
      [[maybe_unused]] const auto n = read(ring.wake_fd(), &count, sizeof count);
      while (const Frame* f = ring.front()) {
        if (frames.load() > 0 && f->step != last_step.load() + 1) gap = true;
        last_step = f->step;
        ring.pop();
        ++frames;
      }
    }
  });
  host.start();
  auto wait_for_frames = [&](std::int64_t n) {
    while (frames.load() < n) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  };
  wait_for_frames(300);  // warm-up: stream buffers, the ring's first pass
  const long before = testing::heap_allocations();
  const std::int64_t from = frames.load();
  wait_for_frames(from + 3000);
  const long after = testing::heap_allocations();
  const std::int64_t counted = frames.load() - from;
  done = true;
  consumer.join();
  const HostStatus status = host.status();
  host.stop();
  std::filesystem::remove_all(runs);
  EXPECT_EQ(after - before, 0) << "allocations in " << counted << " steps";
  EXPECT_GE(counted, 3000);
  EXPECT_FALSE(gap.load() && status.frames_dropped == 0) << "a frame went missing without being counted as dropped";
  EXPECT_EQ(status.contended_drains, 0);  // nobody pushed
  // The counter itself works: a heap allocation is seen.
  auto probe = std::make_unique<double>(1.0);
  EXPECT_GT(testing::heap_allocations(), after);
}

}  // namespace
}  // namespace marops::server
