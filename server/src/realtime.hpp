#pragma once
// Real-time scheduling of the stepping thread (marops serve --rt-priority): SCHED_FIFO at a priority for the calling
// thread and the process's memory locked (mlockall MCL_CURRENT | MCL_FUTURE, so no page fault stalls a step), where
// the process may. Other threads keep the policy they were created with (the network thread is started before the
// stepping thread asks, so it stays at normal scheduling, below it). Without the privilege the thread keeps normal
// scheduling; the outcome is one line for the log saying what was granted, what failed and why. The system calls are
// injected (RealtimeCalls) so the decision is tested without privilege changes (tests/server/realtime_test.cpp).
#include <cstdint>
#include <functional>
#include <string>

namespace marops::server {

// Priorities the option accepts (99, the top, is left to the kernel's own threads).
inline constexpr int min_rt_priority = 1;
inline constexpr int max_rt_priority = 98;

struct RealtimeCalls {
  // pthread_setschedparam(pthread_self(), SCHED_FIFO, priority): 0 or the error number.
  std::function<int(int priority)> set_fifo;
  // mlockall(MCL_CURRENT | MCL_FUTURE): 0 or the error number.
  std::function<int()> lock_memory;
  // RLIMIT_MEMLOCK's soft limit in bytes, or -1 when unlimited.
  std::function<std::int64_t()> memlock_limit;
  // True when the effective user is root (locking is then not bounded by RLIMIT_MEMLOCK).
  std::function<bool()> privileged;
};

// The real system calls.
RealtimeCalls system_realtime_calls();

struct RealtimeOutcome {
  bool fifo = false;           // the calling thread now runs SCHED_FIFO at the priority
  bool memory_locked = false;  // mlockall succeeded
  std::string message;         // the one log line (empty when nothing was asked)
};

// priority 0: nothing is asked. Otherwise asks for SCHED_FIFO at `priority` (min_rt_priority..max_rt_priority) and,
// when the process may lock all of its memory without future allocations failing (root, or RLIMIT_MEMLOCK
// unlimited), locks it. Never throws for a refusal: the thread then keeps normal scheduling.
RealtimeOutcome apply_realtime(int priority, const RealtimeCalls& calls);

// Names the calling thread (up to 15 characters; shown by ps -L and top -H).
void set_thread_name(const char* name);

}  // namespace marops::server
