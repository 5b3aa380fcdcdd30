#pragma once
// Helpers of the isolation tests: the test FMUs this folder builds (CMakeLists.txt), the host executable named for
// every import of the test process (MAROPS_FMU_HOST), and whether the test process has a child left to reap.
#include <sys/wait.h>

#include <cerrno>
#include <cstdlib>
#include <string>

#include "fmu_test_support.hpp"

namespace fmu_test {

// <build>/tests/fmi/test_fmus/<id>.fmu: Counter, Segfault, Abort, Hang, Exit (FMI 2.0); Dahlquist1, Incomplete1
// (FMI 1.0).
inline std::string test_fmu(const std::string& id) { return std::string(MAROPS_TEST_FMUS) + "/" + id + ".fmu"; }

// The test binary is not next to the host executable: name it for the imports of this process (scenarios and the
// served run included), unless the environment already does.
inline const bool host_named = [] { return ::setenv("MAROPS_FMU_HOST", MAROPS_FMU_HOST_PATH, 0) == 0; }();

// True when no child of this process is left, running or unreaped (waitpid of any child finds none).
inline bool no_child_left() {
  int status = 0;
  return ::waitpid(-1, &status, WNOHANG) == -1 && errno == ECHILD;
}

}  // namespace fmu_test
