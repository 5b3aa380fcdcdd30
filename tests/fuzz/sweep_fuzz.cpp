// libFuzzer harness of the sweep file reader: one sweep document per input, read from text under the virtual name
// scenarios/fuzz_sweep.json. A refusal is an Error of category config; anything else escaping (a crash, a sanitizer
// report, another exception type or category) is a finding, and so is an accepted level that is not finite.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <string_view>

#include "marops/core/error.hpp"
#include "sweep_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const marops::app::Sweep sweep = marops::app::parse_sweep(text, "scenarios/fuzz_sweep.json");
    for (const auto& factor : sweep.factors) {
      for (const auto& level : factor.levels) {
        for (double x : level.second) {
          if (!std::isfinite(x)) {
            std::cerr << "sweep: accepted a level that is not finite: " << factor.name << "/" << level.first << "\n";
            std::abort();
          }
        }
      }
    }
  } catch (const marops::Error& e) {
    if (e.category() != marops::ErrorCategory::config) throw;
  }
  return 0;
}
