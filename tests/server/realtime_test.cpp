// The real-time scheduling decision (realtime.hpp) against injected system calls: no privilege is changed here.
#include "realtime.hpp"

#include <gtest/gtest.h>

#include <cerrno>

namespace marops::server {
namespace {

struct Calls {
  int fifo_result = 0;
  int lock_result = 0;
  std::int64_t memlock_limit = -1;
  bool privileged = true;
  int fifo_calls = 0, lock_calls = 0, asked_priority = -1;

  RealtimeCalls make() {
    RealtimeCalls c;
    c.set_fifo = [this](int p) {
      ++fifo_calls;
      asked_priority = p;
      return fifo_result;
    };
    c.lock_memory = [this] {
      ++lock_calls;
      return lock_result;
    };
    c.memlock_limit = [this] { return memlock_limit; };
    c.privileged = [this] { return privileged; };
    return c;
  }
};

bool one_line(const std::string& s) { return !s.empty() && s.find('\n') == std::string::npos; }

TEST(Realtime, GrantedSchedulingAndLockedMemory) {
  Calls calls;
  const auto o = apply_realtime(10, calls.make());
  EXPECT_TRUE(o.fifo);
  EXPECT_TRUE(o.memory_locked);
  EXPECT_EQ(calls.asked_priority, 10);
  EXPECT_EQ(calls.lock_calls, 1);
  EXPECT_TRUE(one_line(o.message));
  EXPECT_NE(o.message.find("SCHED_FIFO priority 10"), std::string::npos) << o.message;
  EXPECT_NE(o.message.find("memory locked"), std::string::npos) << o.message;
}

TEST(Realtime, WithoutThePrivilegeNormalSchedulingAndOneLineSayingWhy) {
  Calls calls;
  calls.fifo_result = EPERM;
  calls.lock_result = EPERM;
  const auto o = apply_realtime(20, calls.make());
  EXPECT_FALSE(o.fifo);
  EXPECT_FALSE(o.memory_locked);
  EXPECT_TRUE(one_line(o.message));
  for (const char* part : {"refused", "pthread_setschedparam SCHED_FIFO priority 20", "Operation not permitted",
                           "CAP_SYS_NICE", "RLIMIT_RTPRIO of at least 20", "keeps normal scheduling", "mlockall"}) {
    EXPECT_NE(o.message.find(part), std::string::npos) << part << " in: " << o.message;
  }
}

TEST(Realtime, ABoundedMemlockLimitIsNotLockedAgainst) {
  // An unprivileged process with RLIMIT_MEMLOCK 8 MiB: MCL_FUTURE would make allocations beyond it fail.
  Calls calls;
  calls.privileged = false;
  calls.memlock_limit = 8 << 20;
  const auto o = apply_realtime(10, calls.make());
  EXPECT_TRUE(o.fifo);  // RLIMIT_RTPRIO may still allow the scheduling
  EXPECT_FALSE(o.memory_locked);
  EXPECT_EQ(calls.lock_calls, 0);
  EXPECT_NE(o.message.find("RLIMIT_MEMLOCK is 8388608 bytes"), std::string::npos) << o.message;
  // Unlimited: locked even without root.
  calls.memlock_limit = -1;
  EXPECT_TRUE(apply_realtime(10, calls.make()).memory_locked);
}

TEST(Realtime, NothingAskedAtPriorityZero) {
  Calls calls;
  const auto o = apply_realtime(0, calls.make());
  EXPECT_FALSE(o.fifo);
  EXPECT_TRUE(o.message.empty());
  EXPECT_EQ(calls.fifo_calls + calls.lock_calls, 0);
}

TEST(Realtime, APriorityOutsideTheRangeIsNotAsked) {
  Calls calls;
  const auto o = apply_realtime(99, calls.make());
  EXPECT_FALSE(o.fifo);
  EXPECT_EQ(calls.fifo_calls, 0);
  EXPECT_TRUE(one_line(o.message));
  EXPECT_NE(o.message.find("outside 1..98"), std::string::npos) << o.message;
}

}  // namespace
}  // namespace marops::server
