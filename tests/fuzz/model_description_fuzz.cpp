// libFuzzer harness of the FMU model-description reader (FMI 1.0, 2.0 and 3.0 modelDescription.xml, the text an FMU
// carries): one description per input, parsed and checked as an FMU import does before it loads any binary. A
// refusal is an Error of category config; anything else escaping (a crash, a sanitizer report, another exception
// type or category) is a finding, and so is an accepted description whose variables break the uniqueness the
// reader promises (two variables of one name).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <set>
#include <string>

#include "description.hpp"
#include "marops/core/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const marops::fmi::FmuDescription d = marops::fmi::parse_description(text, "fuzz.fmu");
    std::set<std::string> names;
    for (const auto& v : d.variables) {
      if (!names.insert(v.name).second) {
        std::cerr << "model description: accepted two variables named '" << v.name << "'\n";
        std::abort();
      }
    }
  } catch (const marops::Error& e) {
    if (e.category() != marops::ErrorCategory::config) throw;
  }
  return 0;
}
