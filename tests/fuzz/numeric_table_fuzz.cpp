// libFuzzer harness of the numeric-table reader. The first byte of an input chooses the rules (header mode, a fixed
// column count, non-finite values allowed, the fewest rows); the rest is the table's text. A refusal is an Error of
// category config; anything else escaping (a crash, a sanitizer report, another exception) is a finding, and so is a
// table that breaks the reader's promises (row-major values, one line per row, finite unless allowed).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>

#include "marops/core/error.hpp"
#include "marops/core/numeric_table.hpp"

namespace {

void require(bool condition, const char* what) {
  if (condition) return;
  std::cerr << "numeric table: broken promise: " << what << "\n";
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const unsigned choice = data[0];
  marops::NumericTableRules rules;
  rules.header = static_cast<marops::NumericTableRules::Header>(choice % 3);
  rules.columns = (choice / 3) % 4;         // 0 (any), 1, 2, 3
  rules.allow_non_finite = ((choice / 12) % 2) == 1;
  rules.min_rows = 1 + (choice / 24) % 3;   // 1..3
  rules.min_columns = rules.columns == 0 ? 1 : rules.columns;
  rules.what = "fuzz table";
  std::istringstream in(std::string(reinterpret_cast<const char*>(data) + 1, size - 1));
  try {
    const marops::NumericTable table = marops::read_numeric_table(in, "fuzz.csv", rules);
    require(table.values.size() == table.rows() * table.width, "values.size() == rows * width");
    require(table.rows() >= rules.min_rows, "rows >= min_rows");
    require(table.width >= rules.min_columns, "width >= min_columns");
    require(rules.columns == 0 || table.width == rules.columns, "width == columns");
    require(table.names.empty() || table.names.size() == table.width ||
                rules.header != marops::NumericTableRules::Header::required,
            "a required header names every column");
    for (double v : table.values) require(rules.allow_non_finite || std::isfinite(v), "finite values");
    for (std::size_t c = 0; c < table.width; ++c) require(table.column(c).size() == table.rows(), "column size");
  } catch (const marops::Error& e) {
    if (e.category() != marops::ErrorCategory::config) throw;
  }
  return 0;
}
