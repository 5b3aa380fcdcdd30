#pragma once
// One instance of an exported FMU: the native component behind the FMI 2.0 Co-Simulation calls (fmi2_functions.cpp
// turns each call into one method here and every exception into fmi2Error with the message logged).
//   instantiate: the component of resources/marops_component.json's type is created;
//   fmi2SetupExperiment: start, stop and tolerance kept;
//   fmi2EnterInitializationMode: setup (instance name, times, tolerance, seed mixed with the instance name, data
//     directory resources/), the resource's parameter values set, then the values set before this call;
//   fmi2ExitInitializationMode: initialize; fmi2DoStep: do_step; fmi2Reset: a new component, as instantiated.
// Time: a communication point t and a step h in seconds become the core's nanoseconds by rounding each to the nearest
// nanosecond (from_seconds(t), from_seconds(h)); a master that counts nanoseconds and passes t_ns * 1e-9 gets back
// exactly its t_ns and dt_ns.
// Integers: the core's are 64-bit, fmi2Integer is 32-bit: a set widens; a get of a value outside [-2^31, 2^31-1]
// fails (fmi2Error, naming the variable), it is never wrapped.
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "marops/core/component.hpp"
#include "marops/fmi_export/component_spec.hpp"

namespace marops::fmi_export {

class ExportedInstance {
 public:
  ExportedInstance(std::string instance_name, ComponentSpec spec, std::string resource_directory);

  void setup_experiment(std::optional<double> tolerance, double start_s, std::optional<double> stop_s);
  void enter_initialization();
  void exit_initialization();
  void do_step(double t_s, double h_s);
  void terminate();
  void reset();

  void get_real(const value_ref* refs, std::size_t n, double* values) const;
  void get_integer(const value_ref* refs, std::size_t n, int* values) const;
  void get_boolean(const value_ref* refs, std::size_t n, int* values) const;
  // The texts stay valid until the next get_string.
  void get_string(const value_ref* refs, std::size_t n, const char** values);
  void set_real(const value_ref* refs, std::size_t n, const double* values);
  void set_integer(const value_ref* refs, std::size_t n, const int* values);
  void set_boolean(const value_ref* refs, std::size_t n, const int* values);
  void set_string(const value_ref* refs, std::size_t n, const char* const* values);

  ComponentState save() const { return component_->save_state(); }
  void restore(const ComponentState& state) { component_->restore_state(state); }

  const std::string& name() const { return name_; }

 private:
  void create();
  void apply_parameters();
  // Before setup a set is kept and replayed after the resource's parameters (enter_initialization).
  bool deferred(std::function<void()> set);

  std::string name_;
  ComponentSpec spec_;
  std::string resources_;
  std::unique_ptr<Component> component_;
  std::optional<double> tolerance_;
  double start_s_ = 0.0;
  std::optional<double> stop_s_;
  bool set_up_ = false;
  std::vector<std::function<void()>> pending_;
  std::vector<std::string> texts_;
};

}  // namespace marops::fmi_export
