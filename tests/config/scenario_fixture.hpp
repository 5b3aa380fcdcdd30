#pragma once
// The fixture of the scenario tests: a folder of their own with write() (temp_dir_test.hpp), and error_of(): the
// message load_scenario throws for a file, or "no error" (error_message.hpp); read_text() and has() for files and
// messages.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "../common/error_message.hpp"
#include "../common/temp_dir_test.hpp"
#include "marops/config/scenario.hpp"
#include "marops/models/register.hpp"

namespace marops::test_support {

inline std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream b;
  b << in.rdbuf();
  return b.str();
}

inline bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

class ScenarioFixture : public TempDirTest {
 protected:
  using TempDirTest::TempDirTest;
  std::string error_of(const std::string& path, const ScenarioOverrides& o = {}) {
    return error_message([&] { load_scenario(path, models::builtin_registry(), o); });
  }
};

}  // namespace marops::test_support
