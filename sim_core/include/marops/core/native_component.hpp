#pragma once
// Base class for C++ models. A model declares each variable in one line in its constructor, bound to a member:
//
//   real("x", &x_m_, Causality::output, "m", "position");
//   parameter("m", &mass_kg_, 1.0, "kg", "mass").min(1e-9);          // a parameter with its default
//   real_array("craneSetPoint1", set_point_.data(), 4, Causality::input, "", "operator speeds");  // [1]..[4]
//   real_vector({"est.north", "est.east", "est.yaw"}, est_position_.data(), Causality::output, {"m", "m", "rad"},
//               "estimated low-frequency position");                 // a vector whose elements have names of their own
//
// A parameter is declared in one row: member, name, default, unit, description and range; the member is declared in
// the header without an initializer (the row sets it), so each fact about a parameter stands in one place.
//
// Internal state that is not a variable (filters, discrete integrators, flags, counters, random engines) is declared
// the same way, once, bound to its member:
//
//   state("filter", x_.data(), x_.size());
//   state("started", &started_);
//
// The base then implements batched get/set, the lifecycle order, save/restore of every bound variable and declared
// state (a model writes no save or restore code; see declared_state.hpp), and the check of every real parameter
// (finite, within min/max) at initialize(), naming the parameter in the error.
// Derived classes implement the on_* hooks; they are called in lifecycle order only.
#include <cstdint>
#include <initializer_list>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "marops/core/component.hpp"
#include "marops/core/declared_state.hpp"

namespace marops {

class NativeComponent : public Component {
 public:
  const ModelDescription& description() const final { return description_; }
  const std::string& instance_name() const { return context_.instance_name; }
  LifecycleState lifecycle_state() const final { return state_; }
  // The lifecycle, get/set and save/restore (component.hpp). save_state: every bound variable, the lifecycle state and
  // every declared state, described by name. restore_state refuses (Error usage, naming the entry) a state of another
  // type or whose entries differ in name, kind or size; then sets everything and calls on_restore().
  MAROPS_COMPONENT_FINAL_OVERRIDES

  NativeComponent(const NativeComponent&) = delete;
  NativeComponent& operator=(const NativeComponent&) = delete;

 protected:
  explicit NativeComponent(std::string type_name, std::string description = {});

  // Chainable refinement of the variable just declared (of each element, for a vector).
  class VariableBuilder {
   public:
    VariableBuilder(ModelDescription& d, std::size_t index, std::size_t count = 1)
        : description_(d), index_(index), count_(count) {}
    VariableBuilder& min(double v);
    VariableBuilder& max(double v);
    VariableBuilder& range(double lo, double hi) { return min(lo).max(hi); }
    // Bounds given by a real parameter of this component (VariableDescription::min_from/max_from): within
    // [-parameter, parameter] for within_limit.
    VariableBuilder& min_from(const std::string& parameter, double factor = 1.0);
    VariableBuilder& max_from(const std::string& parameter, double factor = 1.0);
    VariableBuilder& within_limit(const std::string& parameter) { return min_from(parameter, -1.0).max_from(parameter); }
    // For integers: the allowed values and their names (also sets min and max to the smallest and largest).
    VariableBuilder& choices(std::initializer_list<VariableDescription::Choice> values);
    VariableBuilder& unit(const std::string& unit);
    VariableBuilder& variability(Variability v);
    // For outputs: inputs this output depends on without delay (for the algebraic-loop check).
    VariableBuilder& depends_on(std::initializer_list<const char*> input_names);
    // For string parameters: the value names a file (see VariableDescription::file_path).
    VariableBuilder& file_path();

   private:
    template <class F>
    VariableBuilder& each(F&& refine);
    ModelDescription& description_;
    std::size_t index_;
    std::size_t count_;
  };

  VariableBuilder real(const std::string& name, double* member, Causality causality, const std::string& unit,
                       const std::string& description);
  VariableBuilder integer(const std::string& name, std::int64_t* member, Causality causality,
                          const std::string& description);
  VariableBuilder boolean(const std::string& name, bool* member, Causality causality, const std::string& description);
  VariableBuilder string(const std::string& name, std::string* member, Causality causality,
                         const std::string& description);
  // A parameter (Causality::parameter) with its default: sets *member = start, then declares it as real(),
  // integer() or boolean() do. parameter_vector and parameter_array do so for real_vector and real_array (count:
  // the number of defaults), with one default per element.
  VariableBuilder parameter(const std::string& name, double* member, double start, const std::string& unit,
                            const std::string& description);
  VariableBuilder parameter(const std::string& name, std::int64_t* member, std::int64_t start,
                            const std::string& description);
  VariableBuilder parameter(const std::string& name, bool* member, bool start, const std::string& description);
  VariableBuilder parameter_vector(const std::vector<std::string>& names, double* first,
                                   const std::vector<double>& starts, const std::vector<std::string>& units,
                                   const std::string& description);
  void parameter_array(const std::string& name, double* first, const std::vector<double>& starts,
                       const std::string& unit, const std::string& description, std::optional<double> min = {},
                       std::optional<double> max = {});
  // The variable declared earlier under this name, to refine it (e.g. one element of an array); throws Error(usage)
  // when there is none.
  VariableBuilder refine(const std::string& name);
  // Declares name[1]..name[count] bound to member[0]..member[count-1]; refinements apply to each element.
  void real_array(const std::string& name, double* first, int count, Causality causality, const std::string& unit,
                  const std::string& description, std::optional<double> min = {}, std::optional<double> max = {});
  // Declares names[k] bound to first[k]: a vector whose elements have names of their own (north, east, heading; x, y,
  // z), with units[k] (a single unit: every element's) and one description for all; refinements apply to each element.
  VariableBuilder real_vector(const std::vector<std::string>& names, double* first, Causality causality,
                              const std::vector<std::string>& units, const std::string& description);

  // Hooks, in lifecycle order. on_setup sees the context; on_initialize runs after parameters were set and checked
  // (throw Error via fail_parameter for a bad combination); on_step advances the model.
  virtual void on_setup(const SetupContext&) {}
  virtual void on_initialize() {}
  virtual void on_step(time_ns t, time_ns dt) = 0;
  virtual void on_terminate() {}
  // After restore_state has set every variable and declared state: rebuild data derived from them (caches). It must
  // not change declared state.
  virtual void on_restore() {}

  // Declared state (see above): count values from first (count 1: a scalar); a vector sized at initialize (a restore
  // needs the same size); a random engine. Names are unique per component; declare in the constructor.
  void state(const std::string& name, double* first, std::size_t count = 1) { state_members_.add(name, first, count); }
  void state(const std::string& name, std::int64_t* first, std::size_t count = 1) {
    state_members_.add(name, first, count);
  }
  void state(const std::string& name, int* first, std::size_t count = 1) { state_members_.add(name, first, count); }
  void state(const std::string& name, bool* first, std::size_t count = 1) { state_members_.add(name, first, count); }
  template <class E, std::enable_if_t<std::is_enum_v<E>, int> = 0>
  void state(const std::string& name, E* first, std::size_t count = 1) {
    state_members_.add(name, first, count);
  }
  void state(const std::string& name, std::vector<double>* values) { state_members_.add(name, values); }
  void state(const std::string& name, std::mt19937_64* engine) { state_members_.add(name, engine); }
  // State the simulator cannot look into (an imported model's serialized state): save returns it as a blob, restore
  // takes it back.
  void opaque_state(const std::string& name, std::function<std::vector<std::uint8_t>()> save,
                    std::function<void(const std::vector<std::uint8_t>&)> restore) {
    state_members_.add_opaque(name, std::move(save), std::move(restore));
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

  friend class ContinuousComponent;  // declares the integrator's state in the general form

  ModelDescription description_;
  std::vector<Binding> reals_, integers_, booleans_, strings_;
  SetupContext context_;
  LifecycleState state_ = LifecycleState::instantiated;
  DeclaredState state_members_;
};

}  // namespace marops
