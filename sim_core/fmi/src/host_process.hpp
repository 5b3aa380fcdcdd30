#pragma once
// The child process of an isolated FMU: spawned (posix_spawn) from the host executable, watched without blocking,
// killed and reaped. The object never leaves a zombie: its destructor kills (SIGKILL) and reaps a child still
// running. How the child ended is told in words: "was killed by signal SIGSEGV (Segmentation fault)", "exited with
// code 3".
#include <sys/types.h>

#include <string>
#include <vector>

namespace marops::fmi {

class HostProcess {
 public:
  // Starts the executable with the arguments; the child gets `shared_fd` (close-on-exec here) as its descriptor
  // `child_fd`, and no other descriptor of this process that is close-on-exec. Throws Error(model) when the
  // executable cannot be started (posix_spawn's reason).
  HostProcess(const std::string& executable, const std::vector<std::string>& arguments, int shared_fd, int child_fd);
  ~HostProcess();
  HostProcess(const HostProcess&) = delete;
  HostProcess& operator=(const HostProcess&) = delete;

  pid_t pid() const { return pid_; }
  // Whether the child has ended (reaped now if it just did).
  bool ended();
  // Whether it was found ended before (no system call).
  bool known_ended() const { return !running_; }
  // Kills a running child (SIGKILL) and reaps it.
  void kill_and_reap();
  // Waits up to timeout_ns for the child to end by itself; then kills it. Returns whether it ended by itself.
  bool reap_within(long long timeout_ns);
  // How it ended, for messages ("" while running).
  const std::string& ending() const { return ending_; }
  // Whether it ended by a signal (a crash, an abort, the kill of a timeout) rather than by exiting.
  bool signalled() const { return signalled_; }

 private:
  void record(int status);
  pid_t pid_ = -1;
  bool running_ = false;
  bool signalled_ = false;
  std::string ending_;
};

// The path of the host executable for isolated FMUs: `explicit_path` when given, else the environment's
// MAROPS_FMU_HOST, else marops-fmu-host in the folder of this process's executable (/proc/self/exe). Throws
// Error(config) naming where it looked when there is none.
std::string find_host_executable(const std::string& explicit_path);

}  // namespace marops::fmi
