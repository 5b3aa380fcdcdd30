#include "exported_instance.hpp"

#include <climits>

#include "marops/core/error.hpp"
#include "marops/core/time.hpp"
#include "marops/models/register.hpp"

namespace marops::fmi_export {

ExportedInstance::ExportedInstance(std::string instance_name, ComponentSpec spec, std::string resource_directory)
    : name_(std::move(instance_name)), spec_(std::move(spec)), resources_(std::move(resource_directory)) {
  create();
}

void ExportedInstance::create() {
  component_ = models::builtin_registry().create(spec_.type);
  set_up_ = false;
  pending_.clear();
}

void ExportedInstance::reset() { create(); }

void ExportedInstance::setup_experiment(std::optional<double> tolerance, double start_s, std::optional<double> stop_s) {
  tolerance_ = tolerance;
  start_s_ = start_s;
  stop_s_ = stop_s;
}

void ExportedInstance::enter_initialization() {
  SetupContext context;
  context.instance_name = name_;
  context.start_time = from_seconds(start_s_);
  context.stop_time = stop_s_ ? from_seconds(*stop_s_) : 0;
  if (tolerance_) context.tolerance = *tolerance_;
  context.seed = instance_seed(spec_.seed, name_);
  context.data_directory = resources_;
  component_->setup(context);
  set_up_ = true;
  apply_parameters();
  for (const auto& set : pending_) set();
  pending_.clear();
}

void ExportedInstance::apply_parameters() {
  const ModelDescription& d = component_->description();
  for (const ParameterValue& p : spec_.parameters) {
    const VariableDescription* v = d.find(p.name);
    if (!v || v->type != p.type) {
      throw_config(spec_.type + ": resources/marops_component.json sets '" + p.name + "', which is no " +
                   to_string(p.type) + " variable of the type");
    }
    const value_ref ref = v->reference;
    switch (p.type) {
      case VariableType::real: component_->set_real(&ref, 1, &p.real); break;
      case VariableType::integer: component_->set_integer(&ref, 1, &p.integer); break;
      case VariableType::boolean: {
        const bool b = p.integer != 0;
        component_->set_boolean(&ref, 1, &b);
        break;
      }
      case VariableType::string: component_->set_string(&ref, 1, &p.text); break;
    }
  }
}

bool ExportedInstance::deferred(std::function<void()> set) {
  if (set_up_) return false;
  pending_.push_back(std::move(set));
  return true;
}

void ExportedInstance::exit_initialization() { component_->initialize(); }

void ExportedInstance::do_step(double t_s, double h_s) { component_->do_step(from_seconds(t_s), from_seconds(h_s)); }

void ExportedInstance::terminate() { component_->terminate(); }

void ExportedInstance::get_real(const value_ref* refs, std::size_t n, double* values) const {
  component_->get_real(refs, n, values);
}

void ExportedInstance::get_integer(const value_ref* refs, std::size_t n, int* values) const {
  for (std::size_t i = 0; i < n; ++i) {
    std::int64_t v = 0;
    component_->get_integer(&refs[i], 1, &v);
    if (v < INT_MIN || v > INT_MAX) {
      throw_usage("fmi2GetInteger: the integer with value reference " + std::to_string(refs[i]) + " is " +
                  std::to_string(v) + ", outside fmi2Integer (32 bits)");
    }
    values[i] = static_cast<int>(v);
  }
}

void ExportedInstance::get_boolean(const value_ref* refs, std::size_t n, int* values) const {
  for (std::size_t i = 0; i < n; ++i) {
    bool b = false;
    component_->get_boolean(&refs[i], 1, &b);
    values[i] = b ? 1 : 0;
  }
}

void ExportedInstance::get_string(const value_ref* refs, std::size_t n, const char** values) {
  texts_.assign(n, {});
  component_->get_string(refs, n, texts_.data());
  for (std::size_t i = 0; i < n; ++i) values[i] = texts_[i].c_str();
}

// After setup a set goes straight to the component, one value at a time for the types that are widened (no
// allocation on the stepping path); before it, the values are copied and the set kept for enter_initialization.
void ExportedInstance::set_real(const value_ref* refs, std::size_t n, const double* values) {
  if (set_up_) {
    component_->set_real(refs, n, values);
    return;
  }
  std::vector<value_ref> r(refs, refs + n);
  std::vector<double> v(values, values + n);
  deferred([this, r, v] { component_->set_real(r.data(), r.size(), v.data()); });
}

void ExportedInstance::set_integer(const value_ref* refs, std::size_t n, const int* values) {
  if (set_up_) {
    for (std::size_t i = 0; i < n; ++i) {
      const std::int64_t v = values[i];
      component_->set_integer(&refs[i], 1, &v);
    }
    return;
  }
  std::vector<value_ref> r(refs, refs + n);
  std::vector<std::int64_t> v(values, values + n);
  deferred([this, r, v] { component_->set_integer(r.data(), r.size(), v.data()); });
}

void ExportedInstance::set_boolean(const value_ref* refs, std::size_t n, const int* values) {
  if (set_up_) {
    for (std::size_t i = 0; i < n; ++i) {
      const bool b = values[i] != 0;
      component_->set_boolean(&refs[i], 1, &b);
    }
    return;
  }
  std::vector<value_ref> r(refs, refs + n);
  std::vector<int> v(values, values + n);
  deferred([this, r, v] { set_boolean(r.data(), r.size(), v.data()); });
}

void ExportedInstance::set_string(const value_ref* refs, std::size_t n, const char* const* values) {
  std::vector<value_ref> r(refs, refs + n);
  std::vector<std::string> v;
  for (std::size_t i = 0; i < n; ++i) v.emplace_back(values[i] ? values[i] : "");
  const auto apply = [this, r, v] { component_->set_string(r.data(), r.size(), v.data()); };
  if (!deferred(apply)) apply();
}

}  // namespace marops::fmi_export
