#pragma once
// Helpers of the validation tests: FMUs written as zip archives (libzip) from their entries, the message of the
// Error(config) an import of one throws, and a table of broken FMUs with the messages they must be refused with.
#include <zip.h>

#include <string>
#include <utility>
#include <vector>

#include "fmu_test_support.hpp"
#include "marops/core/error.hpp"

namespace fmu_test {

using Entries = std::vector<std::pair<std::string, std::string>>;

// Writes a zip archive of the given entries (name, content) and returns its path.
inline std::string write_zip(const std::string& name, const Entries& entries) {
  const fs::path dir = fs::path(test_cache()) / "inputs";  // removed with the test's cache
  fs::create_directories(dir);
  const std::string path = (dir / name).string();
  fs::remove(path);
  int code = 0;
  zip_t* z = zip_open(path.c_str(), ZIP_CREATE | ZIP_TRUNCATE, &code);
  if (!z) throw std::runtime_error("cannot create " + path);
  for (const auto& [entry, content] : entries) {
    zip_source_t* source = zip_source_buffer(z, content.data(), content.size(), 0);  // read at zip_close
    if (!source || zip_file_add(z, entry.c_str(), source, ZIP_FL_OVERWRITE) < 0) {
      throw std::runtime_error(std::string("cannot add ") + entry + ": " + zip_strerror(z));
    }
  }
  if (zip_close(z) != 0) throw std::runtime_error("cannot write " + path);
  return path;
}

// The message of the Error(config) that importing the FMU throws ("" when it is accepted).
inline std::string import_error(const std::string& path) {
  marops::fmi::ImportOptions options;
  options.cache_directory = test_cache();
  try {
    marops::fmi::import_fmu(path, options);
  } catch (const marops::Error& e) {
    EXPECT_EQ(e.category(), marops::ErrorCategory::config) << e.what();
    return e.what();
  }
  return "";
}

// One broken FMU of a validation table: the file's name, its modelDescription.xml, every part its import's message
// must contain, and the archive's other entries.
struct Refusal {
  std::string fmu;
  std::string description;
  std::vector<std::string> expected;
  Entries other_entries = {};
};

// Writes each FMU of the table and expects its import to fail with a message holding every expected part.
inline void expect_refusals(const std::vector<Refusal>& table) {
  for (const Refusal& r : table) {
    SCOPED_TRACE(r.fmu);
    Entries entries = {{"modelDescription.xml", r.description}};
    entries.insert(entries.end(), r.other_entries.begin(), r.other_entries.end());
    const std::string m = import_error(write_zip(r.fmu, entries));
    EXPECT_FALSE(m.empty()) << "accepted";
    for (const std::string& part : r.expected) EXPECT_NE(m.find(part), std::string::npos) << m;
  }
}

}  // namespace fmu_test

#define EXPECT_MESSAGE(message, part) EXPECT_NE((message).find(part), std::string::npos) << (message)

