#include "cli_common.hpp"

#include <unistd.h>

#include <algorithm>

namespace marops::app {

int exit_code_for(const Error& e) {
  switch (e.category()) {
    case ErrorCategory::model:
    case ErrorCategory::solver: return 1;
    case ErrorCategory::config:
    case ErrorCategory::usage: return 2;
    case ErrorCategory::io: return 3;
  }
  return 1;
}

bool stderr_is_terminal() { return isatty(STDERR_FILENO) != 0; }

ProgressBar::ProgressBar(bool enabled) : enabled_(enabled) {}

void ProgressBar::update(double fraction) {
  if (!enabled_) return;
  const int permille = static_cast<int>(std::clamp(fraction, 0.0, 1.0) * 1000.0);
  if (permille / 10 == last_permille_ / 10) return;
  last_permille_ = permille;
  constexpr int width = 40;
  const int filled = permille * width / 1000;
  std::fprintf(stderr, "\r[");
  for (int i = 0; i < width; ++i) std::fputc(i < filled ? '#' : '.', stderr);
  std::fprintf(stderr, "] %3d %%", permille / 10);
  std::fflush(stderr);
}

void ProgressBar::finish() {
  if (enabled_ && last_permille_ >= 0) std::fprintf(stderr, "\n");
}

}  // namespace marops::app
