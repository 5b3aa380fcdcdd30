#pragma once
// Drives one VesselModel through its lifecycle (setup, parameters, initialize, steps) for the tests.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <memory>
#include <string>

#include "marops/models/vessel/vessel_model.hpp"

namespace vessel_test {

constexpr double pi = 3.14159265358979323846;

class Harness {
 public:
  explicit Harness(std::uint64_t seed = 1, std::string data_directory = {}) {
    model = std::make_unique<marops::models::VesselModel>();
    marops::SetupContext c;
    c.instance_name = "vesselModel";
    c.seed = seed;
    c.tolerance = 1e-6;
    c.data_directory = std::move(data_directory);
    model->setup(c);
  }
  const marops::VariableDescription& variable(const std::string& name) const {
    const auto* v = model->description().find(name);
    if (!v) throw std::runtime_error("no variable " + name);
    return *v;
  }
  void set(const std::string& name, double value) {
    const auto& v = variable(name);
    if (v.type == marops::VariableType::integer) {
      const std::int64_t i = static_cast<std::int64_t>(value);
      model->set_integer(&v.reference, 1, &i);
    } else {
      model->set_real(&v.reference, 1, &value);
    }
  }
  void set_text(const std::string& name, const std::string& value) { model->set_string(&variable(name).reference, 1, &value); }
  double get(const std::string& name) const {
    const auto& v = variable(name);
    double x = 0.0;
    model->get_real(&v.reference, 1, &x);
    return x;
  }
  void initialize() { model->initialize(); }
  // Steps dt_s for duration_s; calls each(t_end) after each step.
  void run(double duration_s, double dt_s = 0.01, const std::function<void(double)>& each = {}) {
    const marops::time_ns dt = marops::from_seconds(dt_s);
    const auto steps = static_cast<long>(std::llround(duration_s / dt_s));
    for (long i = 0; i < steps; ++i) {
      model->do_step(t_, dt);
      t_ += dt;
      if (each) each(marops::to_seconds(t_));
    }
  }
  double time() const { return marops::to_seconds(t_); }
  void set_time(double seconds) { t_ = marops::from_seconds(seconds); }  // after restore_state
  std::unique_ptr<marops::models::VesselModel> model;

 private:
  marops::time_ns t_ = 0;
};

// Period from upward zero crossings (linear interpolation) of x(t) about its mean over the samples.
inline double zero_crossing_period(const std::vector<double>& t, const std::vector<double>& x) {
  double mean = 0.0;
  for (double v : x) mean += v / x.size();
  std::vector<double> crossings;
  for (std::size_t i = 1; i < x.size(); ++i) {
    const double a = x[i - 1] - mean, b = x[i] - mean;
    if (a < 0.0 && b >= 0.0) crossings.push_back(t[i - 1] + (t[i] - t[i - 1]) * (-a) / (b - a));
  }
  if (crossings.size() < 2) return NAN;
  return (crossings.back() - crossings.front()) / (crossings.size() - 1);
}

}  // namespace vessel_test
