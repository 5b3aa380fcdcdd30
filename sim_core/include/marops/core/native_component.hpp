#pragma once
// Base class for C++ models. A model declares each variable in one line in its constructor, bound to a member:
//
//   real("x", &x_m_, Causality::output, "m", "position");
//   real("m", &mass_kg_, Causality::parameter, "kg", "mass").min(1e-9);
//   real_array("craneSetPoint1", set_point_.data(), 4, Causality::input, "", "operator speeds");  // [1]..[4]
//
// The base then implements batched get/set, the lifecycle order, save/restore of every bound variable, and the check of
// every real parameter (finite, within min/max) at initialize(), naming the parameter in the error.
// Derived classes implement the on_* hooks; they are called in lifecycle order only.
#include <cstdint>
#include <initializer_list>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "marops/core/component.hpp"

namespace marops {

class NativeComponent : public Component {
 public:
  const ModelDescription& description() const final { return description_; }
  const std::string& instance_name() const { return context_.instance_name; }

  void setup(const SetupContext& context) final;
  void initialize() final;
  void do_step(time_ns t, time_ns dt) final;
  void terminate() final;
  LifecycleState lifecycle_state() const final { return state_; }

  void get_real(const value_ref* refs, std::size_t n, double* values) const final;
  void get_integer(const value_ref* refs, std::size_t n, std::int64_t* values) const final;
  void get_boolean(const value_ref* refs, std::size_t n, bool* values) const final;
  void get_string(const value_ref* refs, std::size_t n, std::string* values) const final;
  void set_real(const value_ref* refs, std::size_t n, const double* values) final;
  void set_integer(const value_ref* refs, std::size_t n, const std::int64_t* values) final;
  void set_boolean(const value_ref* refs, std::size_t n, const bool* values) final;
  void set_string(const value_ref* refs, std::size_t n, const std::string* values) final;

  ComponentState save_state() const override;
  void restore_state(const ComponentState& state) override;

 protected:
  explicit NativeComponent(std::string type_name, std::string description = {});

  // Chainable refinement of the variable just declared.
  class VariableBuilder {
   public:
    VariableBuilder(ModelDescription& d, std::size_t index) : description_(d), index_(index) {}
    VariableBuilder& min(double v);
    VariableBuilder& max(double v);
    VariableBuilder& range(double lo, double hi) { return min(lo).max(hi); }
    VariableBuilder& variability(Variability v);
    // For outputs: inputs this output depends on without delay (for the algebraic-loop check).
    VariableBuilder& depends_on(std::initializer_list<const char*> input_names);

   private:
    ModelDescription& description_;
    std::size_t index_;
  };

  VariableBuilder real(const std::string& name, double* member, Causality causality, const std::string& unit,
                       const std::string& description);
  VariableBuilder integer(const std::string& name, std::int64_t* member, Causality causality,
                          const std::string& description);
  VariableBuilder boolean(const std::string& name, bool* member, Causality causality, const std::string& description);
  VariableBuilder string(const std::string& name, std::string* member, Causality causality,
                         const std::string& description);
  // Declares name[1]..name[count] bound to member[0]..member[count-1]; refinements apply to each element.
  void real_array(const std::string& name, double* first, int count, Causality causality, const std::string& unit,
                  const std::string& description, std::optional<double> min = {}, std::optional<double> max = {});

  // Hooks, in lifecycle order. on_setup sees the context; on_initialize runs after parameters were set and checked
  // (throw Error via fail_parameter for a bad combination); on_step advances the model.
  virtual void on_setup(const SetupContext&) {}
  virtual void on_initialize() {}
  virtual void on_step(time_ns t, time_ns dt) = 0;
  virtual void on_terminate() {}
  // Model state that is not a bound variable (continuous state, filters, random generators).
  virtual void save_internal(ComponentState&) const {}
  virtual void restore_internal(const ComponentState&, std::size_t& real_cursor, std::size_t& int_cursor) {
    (void)real_cursor;
    (void)int_cursor;
  }

  // Throws Error(config) "<instance>: parameter '<name>' <what>".
  [[noreturn]] void fail_parameter(const std::string& name, const std::string& what) const;
  const SetupContext& context() const { return context_; }

 private:
  void require(LifecycleState expected, const char* operation) const;
  struct Binding {
    void* member;
    std::size_t description_index;
  };
  const Binding& binding(VariableType type, value_ref ref) const;

  ModelDescription description_;
  std::vector<Binding> reals_, integers_, booleans_, strings_;
  SetupContext context_;
  LifecycleState state_ = LifecycleState::instantiated;
};

}  // namespace marops
