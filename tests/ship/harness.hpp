#pragma once
// A component driven by hand in a test: create by registered type name, set and get variables by name, step.
#include <memory>
#include <string>

#include "marops/core/component.hpp"
#include "marops/core/error.hpp"
#include "marops/models/register.hpp"

namespace marops::test {

class Harness {
 public:
  explicit Harness(const std::string& type, const std::string& instance = "uut")
      : component_(models::builtin_registry().create(type)) {
    SetupContext context;
    context.instance_name = instance;
    context.seed = 1;
    component_->setup(context);
  }
  const VariableDescription& variable(const std::string& name) const {
    const VariableDescription* v = component_->description().find(name);
    if (v == nullptr) throw_usage("no variable " + name);
    return *v;
  }
  void set(const std::string& name, double value) {
    const auto& v = variable(name);
    if (v.type == VariableType::real) {
      component_->set_real(&v.reference, 1, &value);
    } else if (v.type == VariableType::integer) {
      const auto k = static_cast<std::int64_t>(value);
      component_->set_integer(&v.reference, 1, &k);
    } else {
      const bool b = value != 0.0;
      component_->set_boolean(&v.reference, 1, &b);
    }
  }
  double get(const std::string& name) const {
    const auto& v = variable(name);
    if (v.type == VariableType::real) {
      double x = 0;
      component_->get_real(&v.reference, 1, &x);
      return x;
    }
    if (v.type == VariableType::integer) {
      std::int64_t k = 0;
      component_->get_integer(&v.reference, 1, &k);
      return static_cast<double>(k);
    }
    bool b = false;
    component_->get_boolean(&v.reference, 1, &b);
    return b ? 1.0 : 0.0;
  }
  void initialize() { component_->initialize(); }
  void step(double dt_s) {
    const time_ns dt = from_seconds(dt_s);
    component_->do_step(t_, dt);
    t_ += dt;
  }
  double time_s() const { return to_seconds(t_); }
  Component& component() { return *component_; }

 private:
  std::unique_ptr<Component> component_;
  time_ns t_ = 0;
};

}  // namespace marops::test
