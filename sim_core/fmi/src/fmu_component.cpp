#include "fmu_component.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <type_traits>

#include "core_description.hpp"
#include "marops/core/error.hpp"

namespace marops::fmi {


std::string FmuComponent::seconds_text(double t) {
  std::ostringstream out;
  out.precision(12);
  out << t;
  return out.str();
}

FmuComponent::FmuComponent(FmuDescription fmu, std::string folder, LogSink log, StatusNameFn status_name)
    : fmu_(std::move(fmu)), folder_(std::move(folder)), log_(std::move(log)), status_name_(status_name),
      declared_([this] { return instance_ + " (FMU " + fmu_.model_name + ")"; }) {
  build_description();
  declared_.add("time_ns", &now_, 1);
  if (fmu_.can_serialize_state) {
    declared_.add_opaque("fmu_state", [this] { return fmu_save(); },
                         [this](const std::vector<std::uint8_t>& bytes) { fmu_restore(bytes); });
  }
}

void FmuComponent::build_description() {
  description_ = core_description(fmu_);
  std::size_t largest_array = 1;
  for (const FmiVariable& v : fmu_.variables) {
    if (v.causality == "independent") continue;
    largest_array = std::max(largest_array, v.count);
    const VariableType type = core_type(v.type);
    auto& table = tables_[static_cast<int>(type)];
    for (std::size_t e = 0; e < v.count; ++e) {
      table.push_back({v.type, v.reference, static_cast<std::uint32_t>(e), static_cast<std::uint32_t>(v.count),
                       v.negated});
    }
    auto& types = scalar_types_[static_cast<int>(type)];
    if (v.count == 1 && std::find(types.begin(), types.end(), v.type) == types.end()) types.push_back(v.type);
  }
  std::size_t bindings = 0;
  for (const auto& t : tables_) bindings = std::max(bindings, t.size());
  scratch_size_ = std::max(bindings, largest_array);
  refs_.resize(scratch_size_);
  positions_.resize(scratch_size_);
  reals_.resize(scratch_size_);
  integers_.resize(scratch_size_);
  booleans_ = std::make_unique<bool[]>(scratch_size_);
  strings_.resize(scratch_size_);
}

const FmuComponent::Binding& FmuComponent::binding(VariableType type, value_ref ref) const {
  const auto& table = tables_[static_cast<int>(type)];
  if (ref >= table.size()) {
    throw_usage(instance_ + " (FMU " + fmu_.model_name + "): no " + to_string(type) + " variable with reference " +
                std::to_string(ref));
  }
  return table[ref];
}

void FmuComponent::require(bool ok, const char* operation) const {
  if (!ok) {
    throw_usage(instance_ + " (FMU " + fmu_.model_name + "): " + operation + " in state " +
                std::to_string(static_cast<int>(state_)));
  }
}

void FmuComponent::setup(const SetupContext& context) {
  require(state_ == LifecycleState::instantiated, "setup");
  context_ = context;
  instance_ = context.instance_name;
  now_ = context.start_time;
  fmu_instantiate(folder_ + "/resources", to_seconds(context.start_time), to_seconds(context.stop_time),
                  context.stop_time > 0, context.tolerance);
  state_ = LifecycleState::setup_done;
}

void FmuComponent::initialize() {
  require(state_ == LifecycleState::setup_done, "initialize");
  fmu_exit_initialization();
  state_ = LifecycleState::initialized;
}

void FmuComponent::do_step(time_ns t, time_ns dt) {
  require(state_ == LifecycleState::initialized, "do_step");
  now_ = t;
  fmu_step(to_seconds(t), to_seconds(dt));
  now_ = t + dt;
}

void FmuComponent::terminate() {
  if (state_ == LifecycleState::initialized) fmu_terminate();
  state_ = LifecycleState::terminated;
}

void FmuComponent::log(int status, const char* category, const char* message) {
  const LogRecord r{instance_, category ? category : "", status_name_(status), message ? message : ""};
  if (status >= 2) last_error_ = r.message;
  if (log_) log_(r);
  else std::cerr << "fmu " << r.instance << " [" << r.category << "] " << r.status << ": " << r.message << "\n";
}

void FmuComponent::log_format(int status, const char* category, const char* format, std::va_list args) {
  char text[2048];
  std::vsnprintf(text, sizeof text, format ? format : "", args);
  log(status, category, text);
}

void FmuComponent::check(int status, const char* function) {
  if (status == 0) return;
  if (status == 1) {
    log(1, "marops", (std::string(function) + " returned " + status_name_(1)).c_str());
    return;
  }
  fail(std::string(function) + " at t = " + seconds_text(to_seconds(now_)) + " s returned " + status_name_(status) +
       (last_error_.empty() ? "" : " (the FMU logged: " + last_error_ + ")"));
}

void FmuComponent::fail(const std::string& what) {
  if (state_ != LifecycleState::instantiated) state_ = LifecycleState::failed;
  throw_model(instance_ + " (FMU " + fmu_.model_name + ", " + fmu_.file + "): " + what);
}

namespace {

// The value of a negated alias from its base's and back: minus (the most negative 64-bit integer, which has no minus,
// saturates; no FMI 1.0 Integer reaches it). Booleans and strings are never negated (the description refuses them).
template <class T>
T negated(const T& v) {
  if constexpr (std::is_same_v<T, double>) return -v;
  else if constexpr (std::is_same_v<T, std::int64_t>) return v == INT64_MIN ? INT64_MAX : -v;
  else return v;
}

}  // namespace

std::size_t FmuComponent::gather_scalars(VariableType type, FmiType t, const value_ref* refs, std::size_t n) const {
  std::size_t k = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Binding& b = binding(type, refs[i]);
    if (b.count != 1 || b.type != t) continue;
    refs_[k] = b.reference;
    positions_[k++] = i;
  }
  return k;
}

template <class T>
void FmuComponent::get_values(VariableType type, const value_ref* refs, std::size_t n, T* values,
                              T* tmp) const {
  auto* self = const_cast<FmuComponent*>(this);  // the FMU's get functions take a non-const instance
  for (const FmiType t : scalar_types_[static_cast<int>(type)]) {
    const std::size_t k = gather_scalars(type, t, refs, n);
    if (k == 0) continue;
    self->read(t, refs_.data(), k, tmp, k);
    for (std::size_t j = 0; j < k; ++j) {
      const std::size_t i = positions_[j];
      values[i] = binding(type, refs[i]).negated ? negated(tmp[j]) : tmp[j];
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    const Binding& b = binding(type, refs[i]);
    if (b.count == 1) continue;
    self->read(b.type, &b.reference, 1, tmp, b.count);
    values[i] = tmp[b.element];
  }
}

template <class T>
void FmuComponent::set_values(VariableType type, const value_ref* refs, std::size_t n, const T* values,
                              T* tmp) {
  for (const FmiType t : scalar_types_[static_cast<int>(type)]) {
    const std::size_t k = gather_scalars(type, t, refs, n);
    for (std::size_t j = 0; j < k; ++j) {
      const std::size_t i = positions_[j];
      tmp[j] = binding(type, refs[i]).negated ? negated(values[i]) : values[i];
    }
    if (k > 0) write(t, refs_.data(), k, tmp, k);
  }
  for (std::size_t i = 0; i < n; ++i) {
    const Binding& b = binding(type, refs[i]);
    if (b.count == 1) continue;
    read(b.type, &b.reference, 1, tmp, b.count);  // an array is set whole: read it, change one element
    tmp[b.element] = values[i];
    write(b.type, &b.reference, 1, tmp, b.count);
  }
}

void FmuComponent::get_real(const value_ref* refs, std::size_t n, double* values) const {
  get_values(VariableType::real, refs, n, values, reals_.data());
}
void FmuComponent::get_integer(const value_ref* refs, std::size_t n, std::int64_t* values) const {
  get_values(VariableType::integer, refs, n, values, integers_.data());
}
void FmuComponent::get_string(const value_ref* refs, std::size_t n, std::string* values) const {
  get_values(VariableType::string, refs, n, values, strings_.data());
}
void FmuComponent::set_real(const value_ref* refs, std::size_t n, const double* values) {
  set_values(VariableType::real, refs, n, values, reals_.data());
}
void FmuComponent::set_integer(const value_ref* refs, std::size_t n, const std::int64_t* values) {
  set_values(VariableType::integer, refs, n, values, integers_.data());
}
void FmuComponent::set_string(const value_ref* refs, std::size_t n, const std::string* values) {
  set_values(VariableType::string, refs, n, values, strings_.data());
}

void FmuComponent::get_boolean(const value_ref* refs, std::size_t n, bool* values) const {
  get_values(VariableType::boolean, refs, n, values, booleans_.get());
}
void FmuComponent::set_boolean(const value_ref* refs, std::size_t n, const bool* values) {
  set_values(VariableType::boolean, refs, n, values, booleans_.get());
}

ComponentState FmuComponent::save_state() const {
  if (!fmu_.can_serialize_state) {
    throw_usage(instance_ + " (FMU " + fmu_.model_name + "): the FMU cannot save its state (" +
                (fmu_.version == 1 ? "FMI 1.0 has no functions to get and set an FMU's state"
                                   : "its CoSimulation element does not declare canGetAndSetFMUstate and "
                                     "canSerializeFMUstate") + ")");
  }
  require(state_ == LifecycleState::initialized, "save_state");
  ComponentState s;
  s.type_name = description_.type_name;
  declared_.save(s);
  return s;
}

void FmuComponent::restore_state(const ComponentState& state) {
  if (!fmu_.can_serialize_state) save_state();  // throws the message above
  require(state_ == LifecycleState::initialized || state_ == LifecycleState::failed, "restore_state");
  if (state.type_name != description_.type_name) {
    throw_usage(instance_ + ": restore_state: the state is of type '" + state.type_name + "', not '" +
                description_.type_name + "'");
  }
  declared_.check(state);
  declared_.restore(state);
  state_ = LifecycleState::initialized;
}

}  // namespace marops::fmi
