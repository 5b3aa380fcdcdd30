#pragma once
// Helpers shared by the CLI commands: scenario path resolution, exit codes, a terminal progress bar.
#include <cstdint>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <iostream>
#include <string>

#include "marops/core/error.hpp"

namespace marops::app {

// "a positive number of seconds up to 9200000000" (">= 0" when zero is allowed): the expectation of a time field.
std::string seconds_expectation(bool allow_zero = false);
// A number of seconds given as a command-line option: finite, > 0 (>= 0 when zero is allowed), at most max_seconds
// (time.hpp). Throws Error(usage) "<flag>: expected ..., got '<text>'".
double seconds_option(const std::string& flag, const std::string& text, bool allow_zero = false);
// A seed given as a command-line option: decimal digits only, 0 to 2^64 - 1 (no sign: "-1" is refused, not wrapped).
std::uint64_t seed_option(const std::string& flag, const std::string& text);

// Exit codes of `marops`: 0 ok, 1 model/solver failure during a run, 2 usage / configuration, 3 I/O.
int exit_code_for(const Error& e);

// Runs one command's body and turns what it throws into the message on stderr and the exit code: an Error by its
// category, a file-system error as I/O (3), anything else as a failure (1).
template <class F>
int guarded(const char* command, F&& f) {
  try {
    return f();
  } catch (const Error& e) {
    std::cerr << "marops " << command << ": " << to_string(e.category()) << ": " << e.what() << "\n";
    return exit_code_for(e);
  } catch (const std::filesystem::filesystem_error& e) {
    std::cerr << "marops " << command << ": io: " << e.what() << "\n";
    return 3;
  } catch (const std::exception& e) {
    std::cerr << "marops " << command << ": " << e.what() << "\n";
    return 1;
  }
}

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
