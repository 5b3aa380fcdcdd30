// libFuzzer harness of the system-structure readers (SSP 1.0 .ssd and OSP-IS OspSystemStructure.xml, files users
// bring from other tools): the first byte picks the reader ('O': OSP-IS, anything else: SSD), the rest is the file,
// written to a scratch folder of this process and read into a scenario document as `marops run` does before it
// loads any component. A refusal is an Error of category config (or io, for a file the input names that is not
// there); anything else escaping (a crash, a sanitizer report, another exception type or category) is a finding, and
// so is an accepted document without components.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

#include "marops/config/ssp.hpp"
#include "marops/core/error.hpp"

namespace {

const std::filesystem::path& scratch() {
  static const std::filesystem::path dir = [] {
    auto d = std::filesystem::temp_directory_path() / ("marops_system_structure_fuzz_" + std::to_string(getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const bool osp = data[0] == 'O';
  const std::filesystem::path file = scratch() / (osp ? "OspSystemStructure.xml" : "fuzz.ssd");
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data + 1), static_cast<std::streamsize>(size - 1));
  }
  try {
    const marops::SspDocument d = marops::read_ssp_document(file.string(), (scratch() / "cache").string());
    if (!d.scenario.contains("components") || d.scenario["components"].empty()) {
      std::cerr << "system structure: accepted a document without components\n";
      std::abort();
    }
  } catch (const marops::Error& e) {
    if (e.category() != marops::ErrorCategory::config && e.category() != marops::ErrorCategory::io) throw;
  }
  return 0;
}
