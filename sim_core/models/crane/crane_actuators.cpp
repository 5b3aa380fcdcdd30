#include "marops/models/crane/crane.hpp"

#include <algorithm>
#include <cmath>

// Actuators and winch: set-points sanitized and clamped, first-order lag with acceleration limit and strokes,
// exactly stepped; the cubic Hermite curve of the posture and the wire length inside a macro step.
namespace marops::models::crane {

void Crane::report(std::int64_t problem) {
  if (problem == 1) ++rejected_set_points_;
  last_problem_ = problem;
}

double Crane::sanitize_set_point(double value) {
  if (!std::isfinite(value)) {
    report(1);
    return 0.0;
  }
  return value;
}

void Crane::advance_actuators(double dt_s) {
  // References: operator + tip controller, sanitized and clamped to the speed limits.
  double reference[5];
  const double limit[5] = {geometry_.slew_speed_max, geometry_.cylinder_speed_max[0], geometry_.cylinder_speed_max[1],
                           geometry_.cylinder_speed_max[2], winch_speed_max_m_per_s_};
  const auto& tau = actuator_time_constant_s_;
  const auto& acc_max = actuator_acceleration_max_;
  const double lo[5] = {-1e300, geometry_.stroke_min_m[0], geometry_.stroke_min_m[1], geometry_.stroke_min_m[2], wire_length_min_m_};
  const double hi[5] = {1e300, geometry_.stroke_max_m[0], geometry_.stroke_max_m[1], geometry_.stroke_max_m[2], wire_length_max_m_};
  for (int i = 0; i < 4; ++i) reference[i] = sanitize_set_point(set_point1_[i]) + sanitize_set_point(set_point2_[i]);
  reference[4] = sanitize_set_point(winch_set_point_m_per_s_) + sanitize_set_point(load_set_point_m_per_s_);
  bool clamped = false;
  for (int i = 0; i < 5; ++i) {
    if (std::fabs(reference[i]) > limit[i]) {
      reference[i] = std::clamp(reference[i], -limit[i], limit[i]);
      clamped = true;
    }
  }
  if (clamped) {
    ++clamped_set_points_;
    report(2);
  }

  double pos[5] = {actuator_position_[0], actuator_position_[1], actuator_position_[2], actuator_position_[3],
                   wire_length_m_};
  double vel[5] = {actuator_speed_[0], actuator_speed_[1], actuator_speed_[2], actuator_speed_[3],
                   winch_speed_m_per_s_};
  const int n = static_cast<int>(actuator_substeps_);
  const double h = dt_s / n;
  for (int i = 0; i < 5; ++i) {
    const double decay = std::exp(-h / tau[i]);
    for (int k = 0; k < n; ++k) {
      // At a stop, a reference pushing into it becomes 0.
      double target = reference[i];
      if ((pos[i] >= hi[i] && target > 0.0) || (pos[i] <= lo[i] && target < 0.0)) target = 0.0;
      double v_new = target + (vel[i] - target) * decay;  // exact first-order lag over h
      v_new = std::clamp(v_new, vel[i] - acc_max[i] * h, vel[i] + acc_max[i] * h);
      double p_new = pos[i] + 0.5 * (vel[i] + v_new) * h;
      if (p_new >= hi[i]) {
        p_new = hi[i];
        v_new = std::min(v_new, 0.0);
      } else if (p_new <= lo[i]) {
        p_new = lo[i];
        v_new = std::max(v_new, 0.0);
      }
      pos[i] = p_new;
      vel[i] = v_new;
    }
  }
  for (int i = 0; i < 4; ++i) {
    actuator_position_[i] = pos[i];
    actuator_speed_[i] = vel[i];
  }
  wire_length_m_ = pos[4];
  winch_speed_m_per_s_ = vel[4];
}

void Crane::interpolate(double tau, double* q, double* qd, double* qdd) const {
  const double h = step_length_s_;
  if (h <= 0.0) {
    for (int i = 0; i < 5; ++i) {
      q[i] = start_q_[i];
      qd[i] = start_qd_[i];
      qdd[i] = 0.0;
    }
    return;
  }
  // Cubic Hermite between (q0, qd0) at tau = 0 and (q1, qd1) at tau = h.
  const double s = tau / h;
  const double s2 = s * s, s3 = s2 * s;
  const double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s, h01 = -2 * s3 + 3 * s2, h11 = s3 - s2;
  const double d00 = (6 * s2 - 6 * s) / h, d10 = 3 * s2 - 4 * s + 1, d01 = (-6 * s2 + 6 * s) / h, d11 = 3 * s2 - 2 * s;
  const double e00 = (12 * s - 6) / (h * h), e10 = (6 * s - 4) / h, e01 = (-12 * s + 6) / (h * h), e11 = (6 * s - 2) / h;
  for (int i = 0; i < 5; ++i) {
    q[i] = h00 * start_q_[i] + h10 * h * start_qd_[i] + h01 * end_q_[i] + h11 * h * end_qd_[i];
    qd[i] = d00 * start_q_[i] + d10 * start_qd_[i] + d01 * end_q_[i] + d11 * end_qd_[i];
    qdd[i] = e00 * start_q_[i] + e10 * start_qd_[i] + e01 * end_q_[i] + e11 * end_qd_[i];
  }
  // Keep the curve inside the strokes (the Hermite cubic may bulge past a stop reached inside the step).
  for (int i = 1; i < 4; ++i) q[i] = std::clamp(q[i], geometry_.stroke_min_m[i - 1], geometry_.stroke_max_m[i - 1]);
  q[4] = std::clamp(q[4], wire_length_min_m_, wire_length_max_m_);
}

}  // namespace marops::models::crane
