#pragma once
// Helpers shared by the CLI commands: scenario path resolution, exit codes, a terminal progress bar.
#include <cstdio>
#include <string>

#include "marops/core/error.hpp"

namespace marops::app {

// Exit codes of `marops`: 0 ok, 1 model/solver failure during a run, 2 usage / configuration, 3 I/O.
int exit_code_for(const Error& e);

// Prints "[#####.....]  42 %" on stderr when stderr is a terminal (nothing otherwise); finish() ends the line.
class ProgressBar {
 public:
  explicit ProgressBar(bool enabled);
  void update(double fraction);
  void finish();

 private:
  bool enabled_;
  int last_permille_ = -1;
};

bool stderr_is_terminal();

}  // namespace marops::app
