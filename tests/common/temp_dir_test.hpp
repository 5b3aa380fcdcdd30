#pragma once
// A test fixture with a folder of its own, <temp>/marops_<tag>_<pid>, made before each test and removed after it, and
// write(): a file of text in it.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace marops::test_support {

class TempDirTest : public ::testing::Test {
 protected:
  explicit TempDirTest(const std::string& tag)
      : dir_(std::filesystem::temp_directory_path() / ("marops_" + tag + "_" + std::to_string(::getpid()))) {}
  void SetUp() override { std::filesystem::create_directories(dir_); }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  // Writes text to dir_/name and returns the file's path.
  std::string write(const std::string& name, const std::string& text) const {
    const std::filesystem::path p = dir_ / name;
    std::ofstream(p) << text;
    return p.string();
  }

  std::filesystem::path dir_;
};

}  // namespace marops::test_support
