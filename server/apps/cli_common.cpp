#include "cli_common.hpp"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <limits>
#include <sstream>

#include "marops/core/time.hpp"

namespace marops::app {

std::string seconds_expectation(bool allow_zero) {
  std::ostringstream what;
  what << std::setprecision(12) << (allow_zero ? "a number of seconds >= 0" : "a positive number of seconds") << " up to "
       << max_seconds;
  return what.str();
}

double seconds_option(const std::string& flag, const std::string& text, bool allow_zero) {
  char* end = nullptr;
  const double s = text.empty() ? std::nan("") : std::strtod(text.c_str(), &end);
  const bool whole = !text.empty() && end == text.c_str() + text.size();
  if (!whole || !std::isfinite(s) || s < 0 || (s == 0 && !allow_zero) || s > max_seconds) {
    throw_usage(flag + ": expected " + seconds_expectation(allow_zero) + ", got '" + text + "'");
  }
  return s;
}

std::uint64_t seed_option(const std::string& flag, const std::string& text) {
  const std::string what = flag + ": expected an integer from 0 to " +
                           std::to_string(std::numeric_limits<std::uint64_t>::max()) + ", got '" + text + "'";
  if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos) throw_usage(what);
  errno = 0;
  const unsigned long long seed = std::strtoull(text.c_str(), nullptr, 10);
  if (errno == ERANGE) throw_usage(what);
  return static_cast<std::uint64_t>(seed);
}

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
