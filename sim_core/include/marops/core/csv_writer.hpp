#pragma once
// results.csv (docs/results.md): the core's ResultWriter.
#include <cstddef>
#include <fstream>
#include <string>
#include <vector>

#include "marops/core/result_writer.hpp"

namespace marops {

// The CSV format: `time` (s) then one column per variable (full names in the header), numbers in the shortest form that
// reads back to the same double (std::to_chars), no locale.
class CsvWriter : public ResultWriter {
 public:
  explicit CsvWriter(std::string path);
  void open(const System& system, const std::vector<std::string>& columns) override;
  void write_row(time_ns time, const double* values) override;
  void flush() override;
  const std::string& path() const override { return path_; }

 private:
  std::string path_;
  std::size_t columns_ = 0;
  std::vector<char> line_;
  std::ofstream out_;
};

}  // namespace marops
