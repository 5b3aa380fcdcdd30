#include "result_format.hpp"

#include "marops/core/csv_writer.hpp"
#include "marops/core/error.hpp"
#ifdef MAROPS_HAVE_HDF5
#include "hdf5/hdf5_run_writer.hpp"
#include "hdf5/hdf5_table_writer.hpp"
#endif

namespace marops::app {

bool hdf5_available() {
#ifdef MAROPS_HAVE_HDF5
  return true;
#else
  return false;
#endif
}

ResultFormat result_format(const std::string& text, const std::string& option) {
  if (text == "csv") return ResultFormat::csv;
  if (text == "hdf5") {
    if (!hdf5_available()) {
      throw_usage(option + " hdf5: this marops was built without HDF5 (CMake found no libhdf5-dev); use " + option +
                  " csv, or install libhdf5-dev and rebuild");
    }
    return ResultFormat::hdf5;
  }
  throw_usage(option + ": expected csv or hdf5, got '" + text + "'");
}

const char* results_file(ResultFormat format) { return format == ResultFormat::hdf5 ? "results.h5" : "results.csv"; }

std::unique_ptr<ResultWriter> result_writer(ResultFormat format, const std::string& path, const RunInfo& info) {
#ifdef MAROPS_HAVE_HDF5
  if (format == ResultFormat::hdf5) return std::make_unique<hdf5::RunWriter>(path, info);
#else
  (void)info;
  if (format == ResultFormat::hdf5) result_format("hdf5");  // refused
#endif
  return std::make_unique<CsvWriter>(path);
}

void write_hdf5_table(const std::string& path, const ResultTable& table) {
#ifdef MAROPS_HAVE_HDF5
  hdf5::write_table(path, table);
#else
  (void)path;
  (void)table;
  result_format("hdf5");  // refused
#endif
}

}  // namespace marops::app
