#pragma once
// Runs the `marops` binary as a user would: the command line, its exit code and its output (stdout and stderr); and
// the small helpers every command-line test uses (source files, a fresh folder, text files, contains).
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace marops::cli_test {

struct Result {
  int exit_code;
  std::string output;  // stdout and stderr
};

// Runs `marops ARGS` (in folder `cwd` when given); ARGS is shell text, quote what needs it.
inline Result run(const std::string& args, const std::filesystem::path& cwd = {}) {
  const std::string command =
      (cwd.empty() ? std::string() : "cd '" + cwd.string() + "' && ") + std::string(MAROPS_BIN) + " " + args + " 2>&1";
  Result r{-1, {}};
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buffer{};
  while (fgets(buffer.data(), buffer.size(), pipe)) r.output += buffer.data();
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

inline bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

inline std::string source(const std::string& relative) { return std::string(MAROPS_SOURCE_DIR) + "/" + relative; }

// A fresh folder under the system's temporary folder (removed first if it exists; not created).
inline std::filesystem::path temp_dir(const std::string& name) {
  std::filesystem::path p = std::filesystem::temp_directory_path() / ("marops_cli_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(p);
  return p;
}

inline std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

inline void write_text(const std::filesystem::path& path, const std::string& text) {
  std::filesystem::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << text;
}

}  // namespace marops::cli_test
