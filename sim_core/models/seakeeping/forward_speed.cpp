#include "marops/models/seakeeping/forward_speed.hpp"

#include <cmath>
#include <string>

#include "marops/core/error.hpp"

namespace marops::models::seakeeping {

namespace {
constexpr int kSway = 1, kHeave = 2, kPitch = 4, kYaw = 5;
}

Matrix6d forward_speed_coupling() {
  Matrix6d e = Matrix6d::Zero();
  e(kHeave, kPitch) = 1.0;
  e(kSway, kYaw) = -1.0;
  return e;
}

RadiationCoefficients with_forward_speed(const Matrix6d& a0, const Matrix6d& b0, double speed_m_s,
                                         double omega_e_rad_s) {
  if (!std::isfinite(speed_m_s)) throw_usage("forward speed: the speed is not finite");
  if (!(omega_e_rad_s != 0.0) || !std::isfinite(omega_e_rad_s))
    throw_usage("forward speed: the encounter frequency must be finite and non-zero, got " +
                std::to_string(omega_e_rad_s) + " rad/s");
  RadiationCoefficients out{a0, b0};
  if (speed_m_s == 0.0) return out;
  const Matrix6d e = forward_speed_coupling();
  const double u = speed_m_s;
  const double u_w2 = u / (omega_e_rad_s * omega_e_rad_s);
  out.added_mass += -u_w2 * (b0 * e - e.transpose() * b0) + u * u_w2 * (e.transpose() * a0 * e);
  out.damping += u * (a0 * e - e.transpose() * a0) + u * u_w2 * (e.transpose() * b0 * e);
  return out;
}

double encounter_frequency(double omega_rad_s, double heading_rad, double speed_m_s, double gravity_m_s2) {
  const double k = omega_rad_s * omega_rad_s / gravity_m_s2;
  return omega_rad_s - k * speed_m_s * std::cos(heading_rad);
}

}  // namespace marops::models::seakeeping
