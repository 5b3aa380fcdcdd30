#include "realtime.hpp"

#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace marops::server {

RealtimeCalls system_realtime_calls() {
  RealtimeCalls c;
  c.set_fifo = [](int priority) {
    sched_param p{};
    p.sched_priority = priority;
    return pthread_setschedparam(pthread_self(), SCHED_FIFO, &p);  // returns the error number
  };
  c.lock_memory = [] { return mlockall(MCL_CURRENT | MCL_FUTURE) == 0 ? 0 : errno; };
  c.memlock_limit = []() -> std::int64_t {
    rlimit r{};
    if (getrlimit(RLIMIT_MEMLOCK, &r) != 0 || r.rlim_cur == RLIM_INFINITY) return -1;
    return static_cast<std::int64_t>(r.rlim_cur);
  };
  c.privileged = [] { return geteuid() == 0; };
  return c;
}

RealtimeOutcome apply_realtime(int priority, const RealtimeCalls& calls) {
  RealtimeOutcome o;
  if (priority == 0) return o;
  const std::string fifo = "SCHED_FIFO priority " + std::to_string(priority);
  std::string sched_text;
  if (priority < min_rt_priority || priority > max_rt_priority) {
    sched_text = "real-time scheduling not asked: priority " + std::to_string(priority) + " is outside " +
                 std::to_string(min_rt_priority) + ".." + std::to_string(max_rt_priority) +
                 "; the stepping thread keeps normal scheduling";
  } else if (const int err = calls.set_fifo(priority); err == 0) {
    o.fifo = true;
    sched_text = "stepping thread at " + fifo;
  } else {
    sched_text = "real-time scheduling refused (pthread_setschedparam " + fifo + ": " + std::strerror(err) +
                 (err == EPERM ? "; needs CAP_SYS_NICE or an RLIMIT_RTPRIO of at least " + std::to_string(priority) : "") +
                 "), the stepping thread keeps normal scheduling";
  }
  std::string lock_text;
  const std::int64_t limit = calls.memlock_limit();
  if (!calls.privileged() && limit >= 0) {
    lock_text = "memory not locked (RLIMIT_MEMLOCK is " + std::to_string(limit) +
                " bytes: locking all future memory could make allocations fail)";
  } else if (const int err = calls.lock_memory(); err == 0) {
    o.memory_locked = true;
    lock_text = "memory locked";
  } else {
    lock_text = std::string("memory not locked (mlockall: ") + std::strerror(err) + ")";
  }
  o.message = "marops serve: " + sched_text + "; " + lock_text;
  return o;
}

void set_thread_name(const char* name) { pthread_setname_np(pthread_self(), name); }

}  // namespace marops::server
