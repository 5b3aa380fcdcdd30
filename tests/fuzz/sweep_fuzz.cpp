// libFuzzer harness of the sweep file reader: one sweep document per input, read from text under the virtual name
// scenarios/fuzz_sweep.json. A refusal is an Error of category config; anything else escaping (a crash, a sanitizer
// report, another exception type or category) is a finding.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "marops/core/error.hpp"
#include "sweep_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    (void)marops::app::parse_sweep(text, "scenarios/fuzz_sweep.json");
  } catch (const marops::Error& e) {
    if (e.category() != marops::ErrorCategory::config) throw;
  }
  return 0;
}
