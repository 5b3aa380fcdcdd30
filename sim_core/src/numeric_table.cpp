#include "marops/core/numeric_table.hpp"

#include <cmath>
#include <cstdlib>
#include <fstream>

#include "marops/core/error.hpp"

namespace marops {

namespace {

bool is_separator(char c) { return c == ',' || c == ';' || c == ' ' || c == '\t'; }

struct Field {
  std::string text;
  std::size_t column;  // 1-based
};

std::vector<Field> split_fields(const std::string& line) {
  std::vector<Field> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && is_separator(line[i])) ++i;
    if (i == line.size()) break;
    const std::size_t start = i;
    while (i < line.size() && !is_separator(line[i])) ++i;
    out.push_back({line.substr(start, i - start), start + 1});
  }
  return out;
}

bool parse_number(const std::string& text, double& value) {
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  return end != text.c_str() && *end == '\0';
}

class Reader {
 public:
  Reader(const std::string& source, const NumericTableRules& rules) : source_(source), rules_(rules) {}

  [[noreturn]] void fail(int line, std::size_t column, const std::string& message) const {
    std::string m = rules_.what.empty() ? "" : rules_.what + ": ";
    m += source_ + ":" + std::to_string(line);
    if (column > 0) m += ":" + std::to_string(column);
    throw_config(m + ": " + message);
  }

  void line(std::string text, int number, NumericTable& table) {
    if (!text.empty() && text.back() == '\r') text.pop_back();
    const auto first = text.find_first_not_of(" \t");
    if (first == std::string::npos || text[first] == '#') return;
    const auto fields = split_fields(text);
    if (first_line_) {
      first_line_ = false;
      if (header_line(fields)) {
        for (const auto& f : fields) table.names.push_back(f.text);
        if (rules_.header == NumericTableRules::Header::required) {
          check_width(fields.size(), number, "names");
          width_ = fields.size();
        }
        return;
      }
    }
    std::vector<double>& values = table.values;
    const std::size_t row_start = values.size();
    for (const auto& f : fields) {
      double v;
      if (!parse_number(f.text, v)) fail(number, f.column, "'" + f.text + "' is not a number");
      if (!rules_.allow_non_finite && !std::isfinite(v)) fail(number, f.column, "'" + f.text + "' is not finite");
      values.push_back(v);
    }
    const std::size_t n = values.size() - row_start;
    if (width_ == 0) {
      check_width(n, number, "fields");
      width_ = n;
    } else if (n != width_) {
      fail(number, 0, "expected " + std::to_string(width_) + " fields" +
                          (table.lines.empty() && !table.names.empty() ? " (as the header names)" : " (as the rows before)") +
                          ", found " + std::to_string(n));
    }
    table.lines.push_back(number);
  }

  void finish(NumericTable& table) {
    if (rules_.header == NumericTableRules::Header::required && first_line_) throw_config(prefix() + source_ + ": no header line");
    if (table.rows() < rules_.min_rows) {
      throw_config(prefix() + source_ + ": needs at least " + std::to_string(rules_.min_rows) + " data row" +
                   (rules_.min_rows == 1 ? "" : "s") + ", found " + std::to_string(table.rows()));
    }
    table.width = width_;
  }

 private:
  void check_width(std::size_t n, int number, const char* kind) const {
    if (rules_.columns > 0 && n != rules_.columns) {
      fail(number, 0, "expected " + std::to_string(rules_.columns) + " " + kind + ", found " + std::to_string(n));
    }
    if (n < rules_.min_columns) {
      fail(number, 0, "expected at least " + std::to_string(rules_.min_columns) + " " + kind + ", found " + std::to_string(n));
    }
  }

  std::string prefix() const { return rules_.what.empty() ? "" : rules_.what + ": "; }

  bool header_line(const std::vector<Field>& fields) const {
    switch (rules_.header) {
      case NumericTableRules::Header::none: return false;
      case NumericTableRules::Header::required: return true;
      case NumericTableRules::Header::optional: break;
    }
    for (const auto& f : fields) {
      double v;
      if (parse_number(f.text, v)) return false;
    }
    return true;
  }

  const std::string& source_;
  const NumericTableRules& rules_;
  bool first_line_ = true;
  std::size_t width_ = 0;
};

}  // namespace

std::vector<double> NumericTable::column(std::size_t c) const {
  std::vector<double> out;
  out.reserve(rows());
  for (std::size_t r = 0; r < rows(); ++r) out.push_back(at(r, c));
  return out;
}

NumericTable read_numeric_table(std::istream& in, const std::string& source, const NumericTableRules& rules) {
  NumericTable table;
  Reader reader(source, rules);
  std::string text;
  int number = 0;
  while (std::getline(in, text)) reader.line(text, ++number, table);
  reader.finish(table);
  return table;
}

NumericTable read_numeric_table(const std::string& path, const NumericTableRules& rules) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(ErrorCategory::io, (rules.what.empty() ? "" : rules.what + ": ") + "cannot open '" + path + "'");
  return read_numeric_table(in, path, rules);
}

}  // namespace marops
