#include "marops/models/reference/signal_generator.hpp"

#include <algorithm>
#include <cmath>

#include "marops/core/math/constants.hpp"

namespace marops::models {

SignalGenerator::SignalGenerator() : NativeComponent("SignalGenerator", "constant, step, ramp or sine source") {
  parameter("kind", &kind_, constant, "0 constant, 1 step, 2 ramp, 3 sine").range(0, 3);
  parameter("offset", &offset_, 0.0, "", "value before the start time / mean")
      .range(-1.0e9, 1.0e9)
      .variability(Variability::tunable);
  parameter("amplitude", &amplitude_, 1.0, "", "step height, ramp rise or sine amplitude").variability(Variability::tunable);
  parameter("start_time", &start_time_s_, 0.0, "s", "time the step, ramp or sine starts");
  parameter("duration", &duration_s_, 1.0, "s", "ramp duration").min(1e-9);
  parameter("frequency", &frequency_hz_, 1.0, "Hz", "sine frequency").min(0.0);
  parameter("phase", &phase_rad_, 0.0, "rad", "sine phase");
  real("y", &y_, Causality::output, "", "signal");
}

double SignalGenerator::value_at(double t) const {
  using math::two_pi;
  switch (kind_) {
    case step: return offset_ + (t >= start_time_s_ ? amplitude_ : 0.0);
    case ramp: return offset_ + amplitude_ * std::clamp((t - start_time_s_) / duration_s_, 0.0, 1.0);
    case sine:
      return offset_ + (t >= start_time_s_ ? amplitude_ * std::sin(two_pi * frequency_hz_ * (t - start_time_s_) + phase_rad_) : 0.0);
    default: return offset_;
  }
}

void SignalGenerator::on_initialize() { y_ = value_at(to_seconds(context().start_time)); }

void SignalGenerator::on_step(time_ns t, time_ns dt) { y_ = value_at(to_seconds(t + dt)); }

}  // namespace marops::models
