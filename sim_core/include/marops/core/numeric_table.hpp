#pragma once
// A table of numbers in a text file (CSV and its relatives), read by one set of rules wherever the simulator reads one
// (spectrum tables, wave records, force RAO tables, recorded results):
//  - lines end in LF or CRLF;
//  - a line that is empty, blank, or whose first non-blank character is '#' is a comment and skipped;
//  - fields are separated by commas, semicolons, blanks or tabs; a run of separators counts as one, and separators at
//    the start or end of a line are ignored;
//  - the first line that is not a comment may be a header (see Header); every other field must be one number, all of
//    the field consumed by std::strtod (so "1e-3", "-2.5", "7" are numbers; "abc", "1.5x", "1,5" as one field are not);
//  - non-finite values (nan, inf) are refused unless the rules allow them;
//  - every data row has as many fields as the first one (and as the header when the header names the columns).
// A violation throws marops::Error (config) naming the file, line and column (1-based, the field's first character)
// and what was found; a file that cannot be opened throws marops::Error (io).
#include <cstddef>
#include <istream>
#include <string>
#include <vector>

namespace marops {

struct NumericTableRules {
  enum class Header {
    none,      // every non-comment line is data
    optional,  // the first non-comment line is a header when none of its fields is a number
    required,  // the first non-comment line names the columns; data rows have as many fields as it has names
  };
  Header header = Header::optional;
  std::size_t columns = 0;      // required fields per row (0: any, the same in every row)
  std::size_t min_columns = 1;  // fewest fields per row
  std::size_t min_rows = 1;     // fewest data rows
  bool allow_non_finite = false;
  std::string what;  // what the table is, leading each error message ("spectrum table"); may be empty
};

struct NumericTable {
  std::vector<std::string> names;  // the header's fields; empty when the file has no header
  std::size_t width = 0;           // fields per row
  std::vector<double> values;      // row-major, rows() * width
  std::vector<int> lines;          // the file line of each row (1-based), for later messages

  std::size_t rows() const { return lines.size(); }
  double at(std::size_t row, std::size_t column) const { return values[row * width + column]; }
  std::vector<double> column(std::size_t column) const;
};

// Reads the file at path by the rules above.
NumericTable read_numeric_table(const std::string& path, const NumericTableRules& rules);
// Reads a stream; source names it in messages (a path).
NumericTable read_numeric_table(std::istream& in, const std::string& source, const NumericTableRules& rules);

}  // namespace marops
