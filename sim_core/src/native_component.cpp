#include "marops/core/native_component.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "marops/core/error.hpp"

namespace marops {

namespace {
const char* state_name(LifecycleState s) {
  switch (s) {
    case LifecycleState::instantiated: return "instantiated";
    case LifecycleState::setup_done: return "set up";
    case LifecycleState::initialized: return "initialized";
    case LifecycleState::terminated: return "terminated";
    case LifecycleState::failed: return "failed";
  }
  return "?";
}

std::string format_number(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

// One list of bound variables of type T as one saved-state member, each value kept in `column` of ComponentState.
template <typename T, typename Bindings, typename Column>
DeclaredState::Member bound_values(const char* name, const Bindings* list, StateKind kind, Column column) {
  return DeclaredState::Member{
      name, kind, [list] { return list->size(); },
      [list, column](ComponentState& s) {
        for (const auto& b : *list) (s.*column).push_back(*static_cast<const T*>(b.member));
      },
      [list, column](const ComponentState& s, std::size_t offset) {
        for (std::size_t i = 0; i < list->size(); ++i)
          *static_cast<T*>((*list)[i].member) = static_cast<T>((s.*column)[offset + i]);
      }};
}
}  // namespace

NativeComponent::NativeComponent(std::string type_name, std::string description)
    : state_members_([this] { return context_.instance_name + " (" + description_.type_name + ")"; }) {
  description_.type_name = std::move(type_name);
  description_.description = std::move(description);
  // The bound variables and the lifecycle state come first in every saved state.
  state_members_.add(bound_values<double>("real variables", &reals_, StateKind::real, &ComponentState::reals));
  state_members_.add(
      bound_values<std::int64_t>("integer variables", &integers_, StateKind::integer, &ComponentState::integers));
  state_members_.add(
      bound_values<bool>("boolean variables", &booleans_, StateKind::integer, &ComponentState::integers));
  state_members_.add(
      bound_values<std::string>("string variables", &strings_, StateKind::text, &ComponentState::strings));
  state_members_.add("lifecycle state", &state_, 1);
}

// ---- variable declaration ----

template <class F>
NativeComponent::VariableBuilder& NativeComponent::VariableBuilder::each(F&& refine) {
  for (std::size_t i = index_; i < index_ + count_; ++i) refine(description_.variables[i]);
  return *this;
}
NativeComponent::VariableBuilder& NativeComponent::VariableBuilder::min(double v) {
  return each([v](VariableDescription& d) { d.min = v; });
}
NativeComponent::VariableBuilder& NativeComponent::VariableBuilder::max(double v) {
  return each([v](VariableDescription& d) { d.max = v; });
}
NativeComponent::VariableBuilder& NativeComponent::VariableBuilder::min_from(const std::string& parameter, double factor) {
  description_.variables[index_].min_from = VariableDescription::ParameterBound{parameter, factor};
  return *this;
}
NativeComponent::VariableBuilder& NativeComponent::VariableBuilder::max_from(const std::string& parameter, double factor) {
  description_.variables[index_].max_from = VariableDescription::ParameterBound{parameter, factor};
  return *this;
}
NativeComponent::VariableBuilder& NativeComponent::VariableBuilder::choices(
    std::initializer_list<VariableDescription::Choice> values) {
  auto& v = description_.variables[index_];
  v.choices.assign(values.begin(), values.end());
  for (const auto& c : v.choices) {
    const double x = static_cast<double>(c.value);
    v.min = v.min ? std::min(*v.min, x) : x;
    v.max = v.max ? std::max(*v.max, x) : x;
  }
  return *this;
}
NativeComponent::VariableBuilder& NativeComponent::VariableBuilder::unit(const std::string& unit) {
  description_.variables[index_].unit = unit;
  return *this;
}
NativeComponent::VariableBuilder& NativeComponent::VariableBuilder::file_path() {
  return each([](VariableDescription& d) { d.file_path = true; });
}

NativeComponent::VariableBuilder& NativeComponent::VariableBuilder::variability(Variability v) {
  return each([v](VariableDescription& d) { d.variability = v; });
}
NativeComponent::VariableBuilder& NativeComponent::VariableBuilder::depends_on(
    std::initializer_list<const char*> input_names) {
  return each([input_names](VariableDescription& d) {
    for (const char* n : input_names) d.direct_dependencies.emplace_back(n);
  });
}

namespace {
Variability default_variability(Causality c, VariableType t) {
  if (c == Causality::parameter) return Variability::fixed;
  if (t == VariableType::real) return Variability::continuous;
  return Variability::discrete;
}
}  // namespace

#define MAROPS_DECLARE(TYPE_ENUM, LIST, START_EXPR)                                          \
  if (description_.find(name) != nullptr) {                                                  \
    throw_usage(description_.type_name + ": variable '" + name + "' declared twice");        \
  }                                                                                          \
  VariableDescription v;                                                                     \
  v.name = name;                                                                             \
  v.type = TYPE_ENUM;                                                                        \
  v.reference = static_cast<value_ref>(LIST.size());                                         \
  v.causality = causality;                                                                   \
  v.variability = default_variability(causality, TYPE_ENUM);                                 \
  v.description = description;                                                               \
  START_EXPR;                                                                                \
  description_.variables.push_back(std::move(v));                                            \
  LIST.push_back(Binding{member, description_.variables.size() - 1});                        \
  return VariableBuilder(description_, description_.variables.size() - 1)

NativeComponent::VariableBuilder NativeComponent::real(const std::string& name, double* member, Causality causality,
                                                       const std::string& unit, const std::string& description) {
  MAROPS_DECLARE(VariableType::real, reals_, (v.unit = unit, v.start_real = *member));
}
NativeComponent::VariableBuilder NativeComponent::integer(const std::string& name, std::int64_t* member,
                                                          Causality causality, const std::string& description) {
  MAROPS_DECLARE(VariableType::integer, integers_, v.start_real = static_cast<double>(*member));
}
NativeComponent::VariableBuilder NativeComponent::boolean(const std::string& name, bool* member, Causality causality,
                                                          const std::string& description) {
  MAROPS_DECLARE(VariableType::boolean, booleans_, v.start_real = *member ? 1.0 : 0.0);
}
NativeComponent::VariableBuilder NativeComponent::string(const std::string& name, std::string* member,
                                                         Causality causality, const std::string& description) {
  MAROPS_DECLARE(VariableType::string, strings_, v.start_string = *member);
}
#undef MAROPS_DECLARE

NativeComponent::VariableBuilder NativeComponent::parameter(const std::string& name, double* member, double start,
                                                            const std::string& unit, const std::string& description) {
  *member = start;
  return real(name, member, Causality::parameter, unit, description);
}
NativeComponent::VariableBuilder NativeComponent::parameter(const std::string& name, std::int64_t* member,
                                                            std::int64_t start, const std::string& description) {
  *member = start;
  return integer(name, member, Causality::parameter, description);
}
NativeComponent::VariableBuilder NativeComponent::parameter(const std::string& name, bool* member, bool start,
                                                            const std::string& description) {
  *member = start;
  return boolean(name, member, Causality::parameter, description);
}
NativeComponent::VariableBuilder NativeComponent::parameter_vector(const std::vector<std::string>& names,
                                                                   double* first, const std::vector<double>& starts,
                                                                   const std::vector<std::string>& units,
                                                                   const std::string& description) {
  if (starts.size() != names.size()) {
    throw_usage(description_.type_name + ": parameter_vector '" + (names.empty() ? std::string() : names.front()) +
                "' needs one default per element");
  }
  std::copy(starts.begin(), starts.end(), first);
  return real_vector(names, first, Causality::parameter, units, description);
}

void NativeComponent::parameter_array(const std::string& name, double* first, const std::vector<double>& starts,
                                      const std::string& unit, const std::string& description,
                                      std::optional<double> min, std::optional<double> max) {
  std::copy(starts.begin(), starts.end(), first);
  real_array(name, first, static_cast<int>(starts.size()), Causality::parameter, unit, description, min, max);
}

NativeComponent::VariableBuilder NativeComponent::refine(const std::string& name) {
  for (std::size_t i = 0; i < description_.variables.size(); ++i) {
    if (description_.variables[i].name == name) return VariableBuilder(description_, i);
  }
  throw_usage(description_.type_name + ": refine('" + name + "'): no such variable");
}

void NativeComponent::real_array(const std::string& name, double* first, int count, Causality causality,
                                 const std::string& unit, const std::string& description, std::optional<double> min,
                                 std::optional<double> max) {
  for (int i = 0; i < count; ++i) {
    auto b = real(name + "[" + std::to_string(i + 1) + "]", first + i, causality, unit, description);
    if (min) b.min(*min);
    if (max) b.max(*max);
  }
}

NativeComponent::VariableBuilder NativeComponent::real_vector(const std::vector<std::string>& names, double* first,
                                                              Causality causality, const std::vector<std::string>& units,
                                                              const std::string& description) {
  if (names.empty() || (units.size() != 1 && units.size() != names.size())) {
    throw_usage(description_.type_name + ": real_vector '" + (names.empty() ? std::string() : names.front()) +
                "' needs one unit or one per element");
  }
  const std::size_t index = description_.variables.size();
  for (std::size_t k = 0; k < names.size(); ++k) {
    real(names[k], first + k, causality, units.size() == 1 ? units[0] : units[k], description);
  }
  return VariableBuilder(description_, index, names.size());
}

// ---- lifecycle ----

void NativeComponent::require(LifecycleState expected, const char* operation) const {
  if (state_ != expected) {
    throw_usage(context_.instance_name + " (" + description_.type_name + "): " + operation + " called in state " +
                state_name(state_) + ", expected " + state_name(expected));
  }
}

void NativeComponent::setup(const SetupContext& context) {
  require(LifecycleState::instantiated, "setup");
  context_ = context;
  on_setup(context_);
  state_ = LifecycleState::setup_done;
}

void NativeComponent::fail_parameter(const std::string& name, const std::string& what) const {
  throw ParameterError(context_.instance_name + " (" + description_.type_name + "): parameter '" + name + "' " + what,
                       context_.instance_name, name);
}

void NativeComponent::initialize() {
  require(LifecycleState::setup_done, "initialize");
  // Every real parameter must be finite and within its declared range.
  for (const auto& b : reals_) {
    const auto& v = description_.variables[b.description_index];
    if (v.causality != Causality::parameter) continue;
    const double value = *static_cast<double*>(b.member);
    if (!std::isfinite(value)) fail_parameter(v.name, "must be finite, got " + format_number(value));
    if (v.min && value < *v.min) {
      fail_parameter(v.name, "must be >= " + format_number(*v.min) + (v.unit.empty() ? "" : " " + v.unit) + ", got " +
                                 format_number(value));
    }
    if (v.max && value > *v.max) {
      fail_parameter(v.name, "must be <= " + format_number(*v.max) + (v.unit.empty() ? "" : " " + v.unit) + ", got " +
                                 format_number(value));
    }
  }
  for (const auto& b : integers_) {
    const auto& v = description_.variables[b.description_index];
    if (v.causality != Causality::parameter) continue;
    const double value = static_cast<double>(*static_cast<std::int64_t*>(b.member));
    if ((v.min && value < *v.min) || (v.max && value > *v.max)) {
      fail_parameter(v.name, "is out of range [" + (v.min ? format_number(*v.min) : std::string("-inf")) + ", " +
                                 (v.max ? format_number(*v.max) : std::string("inf")) + "], got " +
                                 format_number(value));
    }
  }
  on_initialize();
  state_ = LifecycleState::initialized;
}

void NativeComponent::do_step(time_ns t, time_ns dt) {
  require(LifecycleState::initialized, "do_step");
  try {
    on_step(t, dt);
  } catch (...) {
    state_ = LifecycleState::failed;
    throw;
  }
}

void NativeComponent::terminate() {
  if (state_ == LifecycleState::terminated) return;
  if (state_ == LifecycleState::initialized) on_terminate();
  state_ = LifecycleState::terminated;
}

// ---- values ----

const NativeComponent::Binding& NativeComponent::binding(VariableType type, value_ref ref) const {
  const std::vector<Binding>* list = nullptr;
  switch (type) {
    case VariableType::real: list = &reals_; break;
    case VariableType::integer: list = &integers_; break;
    case VariableType::boolean: list = &booleans_; break;
    case VariableType::string: list = &strings_; break;
  }
  if (ref >= list->size()) {
    throw_usage(context_.instance_name + ": no " + to_string(type) + " variable with value reference " +
                std::to_string(ref));
  }
  return (*list)[ref];
}

void NativeComponent::get_real(const value_ref* refs, std::size_t n, double* values) const {
  for (std::size_t i = 0; i < n; ++i) values[i] = *static_cast<const double*>(binding(VariableType::real, refs[i]).member);
}
void NativeComponent::get_integer(const value_ref* refs, std::size_t n, std::int64_t* values) const {
  for (std::size_t i = 0; i < n; ++i) {
    values[i] = *static_cast<const std::int64_t*>(binding(VariableType::integer, refs[i]).member);
  }
}
void NativeComponent::get_boolean(const value_ref* refs, std::size_t n, bool* values) const {
  for (std::size_t i = 0; i < n; ++i) values[i] = *static_cast<const bool*>(binding(VariableType::boolean, refs[i]).member);
}
void NativeComponent::get_string(const value_ref* refs, std::size_t n, std::string* values) const {
  for (std::size_t i = 0; i < n; ++i) {
    values[i] = *static_cast<const std::string*>(binding(VariableType::string, refs[i]).member);
  }
}
void NativeComponent::set_real(const value_ref* refs, std::size_t n, const double* values) {
  for (std::size_t i = 0; i < n; ++i) *static_cast<double*>(binding(VariableType::real, refs[i]).member) = values[i];
}
void NativeComponent::set_integer(const value_ref* refs, std::size_t n, const std::int64_t* values) {
  for (std::size_t i = 0; i < n; ++i) {
    *static_cast<std::int64_t*>(binding(VariableType::integer, refs[i]).member) = values[i];
  }
}
void NativeComponent::set_boolean(const value_ref* refs, std::size_t n, const bool* values) {
  for (std::size_t i = 0; i < n; ++i) *static_cast<bool*>(binding(VariableType::boolean, refs[i]).member) = values[i];
}
void NativeComponent::set_string(const value_ref* refs, std::size_t n, const std::string* values) {
  for (std::size_t i = 0; i < n; ++i) {
    *static_cast<std::string*>(binding(VariableType::string, refs[i]).member) = values[i];
  }
}

ComponentState NativeComponent::save_state() const {
  ComponentState s;
  s.type_name = description_.type_name;
  state_members_.save(s);
  return s;
}

void NativeComponent::restore_state(const ComponentState& s) {
  if (s.type_name != description_.type_name) {
    throw_usage(context_.instance_name + " (" + description_.type_name + "): restore_state with the state of a " +
                (s.type_name.empty() ? std::string("component of no type") : s.type_name));
  }
  state_members_.restore(s);
  on_restore();
}

}  // namespace marops
