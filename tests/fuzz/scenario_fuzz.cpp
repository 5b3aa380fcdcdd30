// libFuzzer harness of the scenario loader: one scenario document per input, loaded from text under the virtual name
// scenarios/fuzz.json (run from the source folder, so that "extends" and parameter sets reach the real files). A
// refusal is an Error of category config or io (a referenced file that does not exist); anything else escaping (a
// crash, a sanitizer report, another exception type or category) is a finding.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "marops/config/scenario.hpp"
#include "marops/core/error.hpp"
#include "marops/models/register.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const marops::Scenario scenario =
        marops::load_scenario_text(text, "scenarios/fuzz.json", marops::models::builtin_registry());
    marops::check_events_before_end(scenario);
  } catch (const marops::Error& e) {
    if (e.category() != marops::ErrorCategory::config && e.category() != marops::ErrorCategory::io) throw;
  }
  return 0;
}
