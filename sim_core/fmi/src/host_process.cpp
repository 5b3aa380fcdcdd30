#include "host_process.hpp"

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <thread>

#include "marops/core/error.hpp"

extern char** environ;

namespace marops::fmi {

namespace {

std::string signal_text(int signal) {
  const char* abbreviation = ::sigabbrev_np(signal);
  const char* description = ::sigdescr_np(signal);
  std::string text = abbreviation ? std::string("SIG") + abbreviation : "signal " + std::to_string(signal);
  if (description) text += std::string(" (") + description + ")";
  return text;
}

}  // namespace

HostProcess::HostProcess(const std::string& executable, const std::vector<std::string>& arguments, int shared_fd,
                         int child_fd) {
  std::vector<char*> argv;
  argv.push_back(const_cast<char*>(executable.c_str()));
  for (const std::string& a : arguments) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  // The child starts with no signal blocked and the crash and termination signals at their defaults, whatever this
  // process (a server thread) has set: a crash in the FMU then ends the child by that signal, which is reported.
  posix_spawnattr_t attributes;
  ::posix_spawnattr_init(&attributes);
  sigset_t none, defaults;
  sigemptyset(&none);
  sigemptyset(&defaults);
  for (const int s : {SIGSEGV, SIGABRT, SIGBUS, SIGFPE, SIGILL, SIGPIPE, SIGINT, SIGTERM, SIGHUP, SIGCHLD}) {
    sigaddset(&defaults, s);
  }
  ::posix_spawnattr_setsigmask(&attributes, &none);
  ::posix_spawnattr_setsigdefault(&attributes, &defaults);
  ::posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
  posix_spawn_file_actions_t files;
  ::posix_spawn_file_actions_init(&files);
  ::posix_spawn_file_actions_adddup2(&files, shared_fd, child_fd);  // the copy is not close-on-exec
  const int error = ::posix_spawn(&pid_, executable.c_str(), &files, &attributes, argv.data(), environ);
  ::posix_spawn_file_actions_destroy(&files);
  ::posix_spawnattr_destroy(&attributes);
  if (error != 0) {
    throw_model("FMU isolation: cannot start the host process " + executable + ": " + std::strerror(error));
  }
  running_ = true;
}

HostProcess::~HostProcess() { kill_and_reap(); }

void HostProcess::record(int status) {
  running_ = false;
  if (WIFSIGNALED(status)) {
    signalled_ = true;
    ending_ = "was killed by signal " + signal_text(WTERMSIG(status));
  } else if (WIFEXITED(status)) {
    ending_ = "exited with code " + std::to_string(WEXITSTATUS(status));
  } else {
    ending_ = "ended (wait status " + std::to_string(status) + ")";
  }
}

bool HostProcess::ended() {
  if (!running_) return true;
  int status = 0;
  const pid_t r = ::waitpid(pid_, &status, WNOHANG);
  if (r == pid_) {
    record(status);
  } else if (r < 0 && errno == ECHILD) {  // reaped elsewhere (SIGCHLD ignored): the status is lost
    running_ = false;
    ending_ = "ended (its exit status was collected elsewhere)";
  }
  return !running_;
}

void HostProcess::kill_and_reap() {
  if (!running_) return;
  ::kill(pid_, SIGKILL);
  int status = 0;
  pid_t r;
  do {
    r = ::waitpid(pid_, &status, 0);
  } while (r < 0 && errno == EINTR);
  if (r == pid_) record(status);
  else running_ = false;
}

bool HostProcess::reap_within(long long timeout_ns) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::nanoseconds(timeout_ns);
  while (!ended()) {
    if (std::chrono::steady_clock::now() >= deadline) {
      kill_and_reap();
      return false;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return true;
}

std::string find_host_executable(const std::string& explicit_path) {
  namespace fs = std::filesystem;
  if (!explicit_path.empty()) return explicit_path;
  if (const char* env = std::getenv("MAROPS_FMU_HOST"); env && *env) return env;
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  const fs::path candidate = self.parent_path() / "marops-fmu-host";
  if (ec || !fs::exists(candidate)) {
    throw_config("\"isolation\": \"process\" needs the FMU host executable marops-fmu-host next to the running "
                 "program (looked for " + candidate.string() + "; MAROPS_FMU_HOST names another)");
  }
  return candidate.string();
}

}  // namespace marops::fmi
