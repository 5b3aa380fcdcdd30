#pragma once
// SignalGenerator: a discrete source y(t) of kind constant, step, ramp or sine (integer parameter `kind`, 0..3):
//   constant: y = offset
//   step:     y = offset + (t >= start_time ? amplitude : 0)
//   ramp:     y = offset + amplitude * clamp((t - start_time) / duration, 0, 1)
//   sine:     y = offset + (t >= start_time ? amplitude * sin(2 pi f (t - start_time) + phase) : 0)
// The output holds the value at the end of each step (t + dt).
#include "marops/core/native_component.hpp"

namespace marops::models {

class SignalGenerator : public NativeComponent {
 public:
  enum Kind : std::int64_t { constant = 0, step = 1, ramp = 2, sine = 3 };
  SignalGenerator();

 protected:
  void on_initialize() override;
  void on_step(time_ns t, time_ns dt) override;

 private:
  // The signal at time t_s.
  double value_at(double t_s) const;

  // Parameters: each one's name, default, unit and range stand in its declaration row in signal_generator.cpp.
  std::int64_t kind_;
  double offset_;
  double amplitude_;
  double start_time_s_;
  double duration_s_;
  double frequency_hz_;
  double phase_rad_;
  double y_ = 0.0;
};

}  // namespace marops::models
