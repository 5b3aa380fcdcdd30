// libFuzzer harness of the operation file reader (`marops operability`): one operation document per input, read from
// text under the virtual name scenarios/fuzz_operation.json. A refusal is an Error of category config; anything else
// escaping (a crash, a sanitizer report, another exception type or category) is a finding, and so is an accepted
// operation whose grid, search range or criteria break what the reader promises (finite, ordered, within the limits).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <string_view>

#include "marops/core/error.hpp"
#include "operability_file.hpp"

namespace {
[[noreturn]] void finding(const char* what) {
  std::cerr << "operation: accepted " << what << "\n";
  std::abort();
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const marops::app::Operation op = marops::app::parse_operation(text, "scenarios/fuzz_operation.json");
    if (op.tp_s.empty() || op.headings_deg.empty()) finding("an empty grid");
    if (op.tp_s.size() > marops::app::max_operability_grid || op.headings_deg.size() > marops::app::max_operability_grid) {
      finding("a grid over its limit");
    }
    for (double tp : op.tp_s) {
      if (!std::isfinite(tp) || !(tp > 0.0)) finding("a peak period that is not finite and positive");
    }
    for (double h : op.headings_deg) {
      if (!std::isfinite(h)) finding("a heading that is not finite");
    }
    if (!std::isfinite(op.hs.min_m) || !std::isfinite(op.hs.max_m) || !(op.hs.min_m < op.hs.max_m) ||
        !(op.hs.tolerance_m > 0.0)) {
      finding("an Hs search range that is not finite and ordered with a positive tolerance");
    }
    if (op.criteria.empty()) finding("an operation without criteria");
    for (const auto& c : op.criteria) {
      if (!std::isfinite(c.limit)) finding("a criterion limit that is not finite");
    }
  } catch (const marops::Error& e) {
    if (e.category() != marops::ErrorCategory::config) throw;
  }
  return 0;
}
