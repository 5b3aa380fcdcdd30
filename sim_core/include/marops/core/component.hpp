#pragma once
// The component interface: the FMI 2.0 co-simulation lifecycle.
//
//   construct -> setup(context) -> set parameters / start values -> initialize() -> do_step(t, dt)... -> terminate()
//
// Values are exchanged in batches by value reference. A native C++ model derives from NativeComponent (which binds
// variables to members and enforces the order); an FMU wrapper would implement this interface directly.
// Errors: every method may throw marops::Error (category model or solver); after a throw from do_step the component
// is in the Failed state and only terminate(), restore_state() or destruction are allowed.
#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "marops/core/enum_names.hpp"
#include "marops/core/time.hpp"
#include "marops/core/variable.hpp"

namespace marops {

// Solver statistics as (name, value) pairs in a fixed order (CvodeIntegrator::statistics names them).
using SolverStatistics = std::vector<std::pair<std::string, double>>;
// The value named `name`; 0 when the statistics have no such entry (a component without an integrator).
inline double statistic(const SolverStatistics& statistics, const std::string& name) {
  for (const auto& [key, value] : statistics) {
    if (key == name) return value;
  }
  return 0.0;
}

struct IntegratorOptions {
  enum class Method { adams, bdf };
  Method method = Method::bdf;
  double relative_tolerance = 1e-6;
  double absolute_tolerance = 1e-8;
  double max_step_s = 0.0;          // 0: no limit
  long max_steps_per_macro = 50000;  // CVodeSetMaxNumSteps
};

struct SetupContext {
  std::string instance_name;
  time_ns start_time = 0;
  time_ns stop_time = 0;           // 0: open-ended (server)
  double tolerance = 1e-6;         // scenario-wide default relative tolerance
  std::uint64_t seed = 0;          // scenario seed mixed with the instance name
  std::string data_directory;      // directory of the scenario file, for data files a model loads
  bool integrator_overridden = false;
  IntegratorOptions integrator;    // used when integrator_overridden
};

// Saved state of a component (for reset, snapshots, replay checks). It describes itself: `entries` name what the
// lists hold, in order (each entry's values are list[offset] .. list[offset + count - 1] of the list of its kind), so a
// restore into a component whose state has other names, kinds or sizes is refused with the entry named.
//   real: reals; integer: integers (integers, booleans as 0/1, enumerations); text: strings (string variables, the
//   text form of a random engine); opaque: opaque, one blob per entry (count 1): state the simulator cannot look
//   into, e.g. an imported FMU's serialized FMU state.
enum class StateKind { real, integer, text, opaque };
extern const EnumNames<StateKind, 4> state_kind_names;  // enum_names.hpp
const char* to_string(StateKind k);

struct StateEntry {
  std::string name;
  StateKind kind = StateKind::real;
  std::size_t offset = 0;
  std::size_t count = 0;
};

struct ComponentState {
  std::string type_name;  // the component type that saved it
  std::vector<StateEntry> entries;
  std::vector<double> reals;
  std::vector<std::int64_t> integers;
  std::vector<std::string> strings;
  std::vector<std::vector<std::uint8_t>> opaque;

  // nullptr when no entry has this name.
  const StateEntry* find(const std::string& name) const;
};

enum class LifecycleState { instantiated, setup_done, initialized, terminated, failed };

class Component {
 public:
  virtual ~Component() = default;

  virtual const ModelDescription& description() const = 0;

  virtual void setup(const SetupContext& context) = 0;
  virtual void initialize() = 0;
  // Advance from t to t + dt. Outputs after the call hold values at t + dt.
  virtual void do_step(time_ns t, time_ns dt) = 0;
  virtual void terminate() = 0;
  virtual LifecycleState lifecycle_state() const = 0;

  // Batched access by value reference. n is the length of both arrays. Throws Error(usage) for an unknown reference.
  virtual void get_real(const value_ref* refs, std::size_t n, double* values) const = 0;
  virtual void get_integer(const value_ref* refs, std::size_t n, std::int64_t* values) const = 0;
  virtual void get_boolean(const value_ref* refs, std::size_t n, bool* values) const = 0;
  virtual void get_string(const value_ref* refs, std::size_t n, std::string* values) const = 0;
  virtual void set_real(const value_ref* refs, std::size_t n, const double* values) = 0;
  virtual void set_integer(const value_ref* refs, std::size_t n, const std::int64_t* values) = 0;
  virtual void set_boolean(const value_ref* refs, std::size_t n, const bool* values) = 0;
  virtual void set_string(const value_ref* refs, std::size_t n, const std::string* values) = 0;

  virtual ComponentState save_state() const = 0;
  virtual void restore_state(const ComponentState& state) = 0;

  // Solver statistics as (name, value) pairs for summaries; empty for components without an integrator.
  virtual SolverStatistics statistics() const { return {}; }
};

}  // namespace marops

// The overrides every concrete component type declares final (NativeComponent, fmi::FmuComponent): the lifecycle
// calls, batched get/set by value reference and whole-state save/restore, written once here so that the interface and
// its implementations cannot drift apart. Used inside the class body, under an access specifier.
#define MAROPS_COMPONENT_FINAL_OVERRIDES                                                        \
  void setup(const SetupContext& context) final;                                                \
  void initialize() final;                                                                      \
  void do_step(time_ns t, time_ns dt) final;                                                    \
  void terminate() final;                                                                       \
  void get_real(const value_ref* refs, std::size_t n, double* values) const final;              \
  void get_integer(const value_ref* refs, std::size_t n, std::int64_t* values) const final;     \
  void get_boolean(const value_ref* refs, std::size_t n, bool* values) const final;             \
  void get_string(const value_ref* refs, std::size_t n, std::string* values) const final;       \
  void set_real(const value_ref* refs, std::size_t n, const double* values) final;              \
  void set_integer(const value_ref* refs, std::size_t n, const std::int64_t* values) final;     \
  void set_boolean(const value_ref* refs, std::size_t n, const bool* values) final;             \
  void set_string(const value_ref* refs, std::size_t n, const std::string* values) final;       \
  ComponentState save_state() const final;                                                      \
  void restore_state(const ComponentState& state) final;
