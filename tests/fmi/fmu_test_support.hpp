#pragma once
// Helpers of the FMU tests: where the Reference FMUs are, a skip when they are absent, a private cache folder, a
// component driven by variable names, and the reference result CSV an FMU carries.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <unistd.h>
#include <string>
#include <vector>

#include "marops/core/component.hpp"
#include "marops/fmi/fmu.hpp"

namespace fmu_test {

namespace fs = std::filesystem;

// <shared>/fmus/reference-fmi<version>/<model>.fmu
inline std::string reference_fmu(int version, const std::string& model) {
  const char* env = std::getenv("MAROPS_FMU_DIR");
  const std::string root = env && *env ? env : MAROPS_FMU_DIR;
  return root + "/reference-fmi" + std::to_string(version) + "/" + model + ".fmu";
}

#define FMU_OR_SKIP(path)                                                                                          \
  do {                                                                                                             \
    if (!std::filesystem::exists(path)) {                                                                          \
      GTEST_SKIP() << "the Reference FMUs are not there (" << (path)                                              \
                   << "): put the shared test files next to the source tree or set MAROPS_FMU_DIR";                \
    }                                                                                                              \
  } while (0)

// The FMU cache folder of this test process (in the temp folder), removed when the process exits.
inline std::string test_cache() {
  return (fs::temp_directory_path() / ("marops-fmu-test-" + std::to_string(::getpid()))).string();
}
inline const struct CacheRemover {
  ~CacheRemover() {
    std::error_code ignore;
    fs::remove_all(test_cache(), ignore);
  }
} cache_remover;

struct Captured {
  std::vector<marops::fmi::LogRecord> records;
};

// An imported FMU set up at t = 0 with a fixed step, its variables by name.
class Fmu {
 public:
  explicit Fmu(const std::string& path, double stop_s = 0.0, const std::string& instance = "fmu",
               marops::fmi::Isolation isolation = marops::fmi::Isolation::in_process,
               double timeout_s = marops::fmi::default_timeout_s) {
    marops::fmi::ImportOptions options;
    options.cache_directory = test_cache();
    options.isolation = isolation;
    options.timeout_s = timeout_s;
    auto log = log_;
    options.log = [log](const marops::fmi::LogRecord& r) { log->records.push_back(r); };
    component_ = marops::fmi::import_fmu(path, options);
    marops::SetupContext context;
    context.instance_name = instance;
    context.stop_time = marops::from_seconds(stop_s);
    component_->setup(context);
  }
  marops::Component& component() { return *component_; }
  const marops::VariableDescription& var(const std::string& name) const {
    const auto* v = component_->description().find(name);
    if (!v) throw std::runtime_error("no variable " + name);
    return *v;
  }
  double real(const std::string& name) const {
    double x = 0;
    component_->get_real(&var(name).reference, 1, &x);
    return x;
  }
  std::int64_t integer(const std::string& name) const {
    std::int64_t x = 0;
    component_->get_integer(&var(name).reference, 1, &x);
    return x;
  }
  bool boolean(const std::string& name) const {
    bool x = false;
    component_->get_boolean(&var(name).reference, 1, &x);
    return x;
  }
  std::string text(const std::string& name) const {
    std::string x;
    component_->get_string(&var(name).reference, 1, &x);
    return x;
  }
  void set(const std::string& name, double x) { component_->set_real(&var(name).reference, 1, &x); }
  void set_integer(const std::string& name, std::int64_t x) { component_->set_integer(&var(name).reference, 1, &x); }
  void set_boolean(const std::string& name, bool x) { component_->set_boolean(&var(name).reference, 1, &x); }
  void set_text(const std::string& name, const std::string& x) { component_->set_string(&var(name).reference, 1, &x); }
  void initialize() { component_->initialize(); }
  void step(marops::time_ns dt) {
    component_->do_step(t_, dt);
    t_ += dt;
  }
  marops::time_ns time() const { return t_; }
  const std::vector<marops::fmi::LogRecord>& log() const { return log_->records; }

 private:
  std::shared_ptr<Captured> log_ = std::make_shared<Captured>();
  std::unique_ptr<marops::Component> component_;
  marops::time_ns t_ = 0;
};

// The reference result an FMU carries: extra/org.fmi-standard.fmi-ls-ref/<model>_out.csv, read from the extracted
// FMU in the cache (columns by header name).
struct ReferenceResult {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  std::size_t column(const std::string& name) const {
    for (std::size_t i = 0; i < columns.size(); ++i) {
      if (columns[i] == name) return i;
    }
    throw std::runtime_error("no column " + name);
  }
};

inline ReferenceResult reference_result(const std::string& fmu_path, const std::string& model) {
  const fs::path csv = fs::path(test_cache()) / marops::fmi::cache_key(fmu_path) / "extra" / "org.fmi-standard.fmi-ls-ref" /
                       (model + "_out.csv");
  std::ifstream in(csv);
  if (!in) throw std::runtime_error("no reference result " + csv.string());
  ReferenceResult r;
  std::string line;
  std::getline(in, line);
  std::stringstream header(line);
  for (std::string c; std::getline(header, c, ',');) r.columns.push_back(c);
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::stringstream fields(line);
    std::vector<double> row;
    for (std::string f; std::getline(fields, f, ',');) row.push_back(f == "true" ? 1.0 : f == "false" ? 0.0 : std::stod(f));
    r.rows.push_back(row);
  }
  return r;
}

}  // namespace fmu_test
