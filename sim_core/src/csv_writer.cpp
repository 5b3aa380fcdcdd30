#include "marops/core/csv_writer.hpp"

#include <charconv>

#include "marops/core/error.hpp"

namespace marops {

CsvWriter::CsvWriter(std::string path) : path_(std::move(path)) {}

void CsvWriter::open(const System&, const std::vector<std::string>& columns) {
  columns_ = columns.size();
  line_.assign(32 * (columns_ + 1) + 16, '\0');
  out_.open(path_, std::ios::out | std::ios::trunc | std::ios::binary);
  if (!out_) throw Error(ErrorCategory::io, "cannot write '" + path_ + "'");
  out_ << "time";
  for (const auto& n : columns) out_ << ',' << n;
  out_ << '\n';
}

void CsvWriter::write_row(time_ns time, const double* values) {
  // Shortest round-trip representation: exact and deterministic, no locale, no allocation.
  char* p = line_.data();
  char* end = line_.data() + line_.size();
  p = std::to_chars(p, end, to_seconds(time)).ptr;
  for (std::size_t i = 0; i < columns_; ++i) {
    *p++ = ',';
    p = std::to_chars(p, end, values[i]).ptr;
  }
  *p++ = '\n';
  out_.write(line_.data(), p - line_.data());
}

void CsvWriter::flush() {
  if (out_.is_open()) out_.flush();
}

}  // namespace marops
