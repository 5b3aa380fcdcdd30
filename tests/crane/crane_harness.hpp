#pragma once
// A Crane (or any native component) driven directly through the component interface, for fixed- and prescribed-base
// tests: set variables by name, step, read by name.
#include <cmath>
#include <memory>
#include <string>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "marops/core/component.hpp"
#include "marops/core/error.hpp"
#include "marops/core/execution.hpp"
#include "marops/models/crane/crane.hpp"

namespace crane_test {

class Harness {
 public:
  explicit Harness(std::unique_ptr<marops::Component> c, double relative_tolerance = 1e-8,
                   double step_s = 0.01)
      : component_(std::move(c)), step_(marops::from_seconds(step_s)) {
    marops::SetupContext context;
    context.instance_name = "crane";
    context.integrator_overridden = true;
    context.integrator.method = marops::IntegratorOptions::Method::adams;
    context.integrator.relative_tolerance = relative_tolerance;
    context.integrator.absolute_tolerance = relative_tolerance * 1e-2;
    component_->setup(context);
  }
  const marops::VariableDescription& var(const std::string& name) const {
    const auto* v = component_->description().find(name);
    if (!v) throw std::runtime_error("no variable " + name);
    return *v;
  }
  void set(const std::string& name, double value) {
    const auto& v = var(name);
    if (v.type == marops::VariableType::boolean) {
      const bool b = value != 0.0;
      component_->set_boolean(&v.reference, 1, &b);
    } else if (v.type == marops::VariableType::integer) {
      const std::int64_t k = static_cast<std::int64_t>(value);
      component_->set_integer(&v.reference, 1, &k);
    } else {
      component_->set_real(&v.reference, 1, &value);
    }
  }
  double get(const std::string& name) const {
    const auto& v = var(name);
    if (v.type == marops::VariableType::boolean) {
      bool b = false;
      component_->get_boolean(&v.reference, 1, &b);
      return b ? 1.0 : 0.0;
    }
    if (v.type == marops::VariableType::integer) {
      std::int64_t k = 0;
      component_->get_integer(&v.reference, 1, &k);
      return static_cast<double>(k);
    }
    double x = 0;
    component_->get_real(&v.reference, 1, &x);
    return x;
  }
  std::string get_string(const std::string& name) const {
    std::string s;
    component_->get_string(&var(name).reference, 1, &s);
    return s;
  }
  void initialize() { component_->initialize(); }
  void step() {
    component_->do_step(time_, step_);
    time_ += step_;
  }
  double time_s() const { return marops::to_seconds(time_); }
  marops::Component& component() { return *component_; }
  // Every real output finite?
  bool outputs_finite() const {
    for (const auto& v : component_->description().variables) {
      if (v.type == marops::VariableType::real && v.causality == marops::Causality::output) {
        double x = 0;
        component_->get_real(&v.reference, 1, &x);
        if (!std::isfinite(x)) return false;
      }
    }
    return true;
  }

 private:
  std::unique_ptr<marops::Component> component_;
  marops::time_ns step_;
  marops::time_ns time_ = 0;
};

// Independent chain of the crane as Eigen transforms (for the kinematics tests against the closed form): Rz(theta1),
// move to the main-boom pivot (-a behind the axis, -b lateral in the slewed frame since the closed form puts the boom
// plane at +b along (sin theta1, -cos theta1), height l0 + l1), raise the boom by theta2 (rotation about the local -y
// axis), along the main boom l2, knuckle theta3, then c along the outer boom's normal. The result is the frame at the
// outer-boom axis start; the tip is at (0, 0, -(l3 + d4)) in it.
inline Eigen::Isometry3d chain_to_outer_boom(const marops::models::crane::CraneGeometry& g,
                                             const marops::models::crane::JointPosition& q) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.rotate(Eigen::AngleAxisd(q.theta1_rad, Eigen::Vector3d::UnitZ()));
  t.translate(Eigen::Vector3d(-g.a_m, -g.b_m, g.l0_m + g.l1_m));
  t.rotate(Eigen::AngleAxisd(-q.theta2_rad, Eigen::Vector3d::UnitY()));
  t.translate(Eigen::Vector3d(g.l2_m, 0, 0));
  t.rotate(Eigen::AngleAxisd(-q.theta3_rad, Eigen::Vector3d::UnitY()));
  t.translate(Eigen::Vector3d(g.c_m, 0, 0));
  return t;
}

// The vector variable name[1], name[2], name[3] of the harness's component.
inline Eigen::Vector3d vec(const Harness& h, const std::string& name) {
  return {h.get(name + "[1]"), h.get(name + "[2]"), h.get(name + "[3]")};
}

// A real variable of a scenario's execution, by its full name.
inline double value(marops::Execution& e, const std::string& name) { return e.get_real(e.system().resolve(name)); }

inline std::unique_ptr<marops::Component> make_crane() { return std::make_unique<marops::models::crane::Crane>(); }

}  // namespace crane_test
