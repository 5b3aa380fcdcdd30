#pragma once
// What the FMI 1.0, 2.0 and 3.0 imports share: the core's model description built from the FMU's variables, the
// core's value references (per core type, positions in a table of bindings to FMU value references and array
// elements), batched get/set grouped per FMI type into one FMU call each, the lifecycle order, the FMU's status and
// logger, and the serialized FMU state as the opaque entry "fmu_state" of the declared state. Fmi1Component,
// Fmi2Component and Fmi3Component make the calls of their standard.
#include <cstdarg>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "description.hpp"
#include "library.hpp"
#include "marops/core/declared_state.hpp"
#include "marops/fmi/fmu.hpp"

namespace marops::fmi {

// The name of a standard's status value ("fmi2Error"); a plain function, so that a message logged while the
// component is being destroyed (an FMU that logs as its instance is freed) is still named.
using StatusNameFn = const char* (*)(int status);

class FmuComponent : public Component {
 public:
  FmuComponent(FmuDescription fmu, std::string folder, LogSink log, StatusNameFn status_name);
  ~FmuComponent() override = default;

  const ModelDescription& description() const final { return description_; }
  LifecycleState lifecycle_state() const final { return state_; }
  MAROPS_COMPONENT_FINAL_OVERRIDES  // the lifecycle, batched get/set, save/restore (component.hpp)

  // The logger's entry point for every standard (status as the standard numbers it).
  void log(int status, const char* category, const char* message);
  // The same for a printf format and its arguments (the loggers of FMI 1.0 and 2.0), formatted with vsnprintf into a
  // buffer of 2 KiB (a longer message is cut there).
  void log_format(int status, const char* category, const char* format, std::va_list args);

 protected:
  // The standard's calls. Each throws through check() on a status of discard, error or fatal.
  // Instantiates and enters initialization mode (at setup: parameters and start values are then set, and values
  // read, in initialization mode); fmu_exit_initialization leaves it (at initialize).
  virtual void fmu_instantiate(const std::string& resources, double start, double stop, bool stop_defined,
                               double tolerance) = 0;
  virtual void fmu_exit_initialization() = 0;
  virtual void fmu_step(double t, double dt) = 0;
  virtual void fmu_terminate() = 0;
  virtual void read(FmiType t, const std::uint32_t* refs, std::size_t n_refs, double* values, std::size_t n) = 0;
  virtual void read(FmiType t, const std::uint32_t* refs, std::size_t n_refs, std::int64_t* values, std::size_t n) = 0;
  virtual void read(FmiType t, const std::uint32_t* refs, std::size_t n_refs, bool* values, std::size_t n) = 0;
  virtual void read(FmiType t, const std::uint32_t* refs, std::size_t n_refs, std::string* values, std::size_t n) = 0;
  virtual void write(FmiType t, const std::uint32_t* refs, std::size_t n_refs, const double* values, std::size_t n) = 0;
  virtual void write(FmiType t, const std::uint32_t* refs, std::size_t n_refs, const std::int64_t* values,
                     std::size_t n) = 0;
  virtual void write(FmiType t, const std::uint32_t* refs, std::size_t n_refs, const bool* values, std::size_t n) = 0;
  virtual void write(FmiType t, const std::uint32_t* refs, std::size_t n_refs, const std::string* values,
                     std::size_t n) = 0;
  virtual std::vector<std::uint8_t> fmu_save() = 0;
  virtual void fmu_restore(const std::vector<std::uint8_t>& bytes) = 0;

  // Logs a warning; throws Error(model) "<instance> (FMU <model>): <function> at t = <t> s returned <status>" (with
  // the FMU's last error message) for discard, error and fatal, and marks the component failed.
  void check(int status, const char* function);
  [[noreturn]] void fail(const std::string& what);
  static std::string seconds_text(double t);  // 12 significant digits
  const FmuDescription& fmu() const { return fmu_; }
  const std::string& instance() const { return instance_; }
  const std::string& folder() const { return folder_; }
  // The largest number of values one FMU call of a scratch buffer holds (every binding, or the largest array).
  std::size_t scratch_size() const { return scratch_size_; }

 private:
  struct Binding {
    FmiType type;
    std::uint32_t reference;
    std::uint32_t element;  // 0-based element of an array
    std::uint32_t count;    // 1 for a scalar
    bool negated;           // FMI 1.0 negatedAlias: the value is minus the FMU's
  };
  void build_description();
  const Binding& binding(VariableType type, value_ref ref) const;
  void require(bool ok, const char* operation) const;
  template <class T>
  void get_values(VariableType type, const value_ref* refs, std::size_t n, T* values, T* tmp) const;
  // The scalar (non-array) variables among refs[0..n) whose FMU type is t: their FMU value references into refs_,
  // their positions in refs into positions_; returns how many.
  std::size_t gather_scalars(VariableType type, FmiType t, const value_ref* refs, std::size_t n) const;
  template <class T>
  void set_values(VariableType type, const value_ref* refs, std::size_t n, const T* values, T* tmp);

  FmuDescription fmu_;
  std::string folder_;
  LogSink log_;
  StatusNameFn status_name_;
  ModelDescription description_;
  std::vector<Binding> tables_[4];           // per core VariableType
  std::vector<FmiType> scalar_types_[4];     // the FMI types of scalars among each table, for grouping
  std::size_t scratch_size_ = 1;
  mutable std::vector<std::uint32_t> refs_;
  mutable std::vector<std::size_t> positions_;
  mutable std::vector<double> reals_;
  mutable std::vector<std::int64_t> integers_;
  mutable std::unique_ptr<bool[]> booleans_;
  mutable std::vector<std::string> strings_;
  std::string instance_;
  LifecycleState state_ = LifecycleState::instantiated;
  SetupContext context_;
  time_ns now_ = 0;
  std::string last_error_;
  DeclaredState declared_;
};

}  // namespace marops::fmi
