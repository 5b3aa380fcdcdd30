#include "marops/models/crane/crane.hpp"

#include <algorithm>

// The payload on the wire: point mass, wire length as a constraint (Baumgarte), tension >= 0.
namespace marops::models::crane {

void Crane::derivatives(double t, const double* x, double* xdot) {
  if (released_) {
    for (int i = 0; i < 6; ++i) xdot[i] = 0.0;
    return;
  }
  const double tau = t - step_start_s_;
  const TipKinematics tip = tip_kinematics(tau);
  double q[5], qd[5], qdd[5];
  interpolate(tau, q, qd, qdd);
  const double length = q[4], length_rate = qd[4], length_acc = qdd[4];

  const Eigen::Vector3d p(x[0], x[1], x[2]), v(x[3], x[4], x[5]);
  const Eigen::Vector3d r = p - tip.position, r_dot = v - tip.velocity;
  const Eigen::Vector3d free_acc =
      Eigen::Vector3d(0.0, 0.0, gravity_m_per_s2_) - (payload_damping_ns_per_m_ / payload_mass_kg_) * v;
  // Constraint C = (r.r - L^2)/2 with C'' = -2 w C' - w^2 C (Baumgarte, critically damped); the tension per unit mass
  // and length lambda follows from r.r'' with r'' = free_acc - a_tip - lambda r.
  const double w = constraint_frequency_rad_per_s_;
  const double c = 0.5 * (r.squaredNorm() - length * length);
  const double c_dot = r.dot(r_dot) - length * length_rate;
  const double rr = std::max(r.squaredNorm(), 1e-12);
  const double numerator = r.dot(free_acc - tip.acceleration) + r_dot.squaredNorm() - length * length_acc -
                           length_rate * length_rate + 2.0 * w * c_dot + w * w * c;
  const double lambda = std::max(0.0, numerator / rr);
  const Eigen::Vector3d a = free_acc - lambda * r;
  for (int i = 0; i < 3; ++i) {
    xdot[i] = v[i];
    xdot[3 + i] = a[i];
  }
}

}  // namespace marops::models::crane
