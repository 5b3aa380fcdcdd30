#include "marops/models/crane/crane_kinematics.hpp"

#include <algorithm>
#include <cmath>

#include "marops/core/math/constants.hpp"

namespace marops::models::crane {

namespace {

using math::half_pi;  // 0.5 pi, the same double as the literal 1.5707963267948966 used before

// Main-boom cylinder: triangle with sides a1 (pivot to cylinder base), 0.5 m (pivot to the cylinder's boom eye) and cl1.
const double main_side_a1 = std::sqrt(1.4 * 1.4 + 0.5 * 0.5);
constexpr double main_side_arm = 0.5;
const double main_alpha = std::atan(0.5 / 1.4);
// Outer-boom cylinder: sides 1.55 m and b2 and cl2.
constexpr double outer_side = 1.55;
const double outer_side_b2 = std::sqrt(0.34 * 0.34 + 0.36 * 0.36);
constexpr double outer_beta = 0.814;
const double outer_gamma = std::atan(0.4 / 1.55);

double clamp_unit(double u) { return std::clamp(u, -1.0, 1.0); }

// (rho, z, lateral) in the boom plane -> crane frame.
Eigen::Vector3d from_boom_plane(double rho, double z, double lateral, double theta1) {
  const double c1 = std::cos(theta1), s1 = std::sin(theta1);
  return {rho * c1 + lateral * s1, rho * s1 - lateral * c1, z};
}

}  // namespace

double main_boom_angle(double cl1_m) {
  const double a1 = main_side_a1, b = main_side_arm;
  const double u = (a1 * a1 + b * b - cl1_m * cl1_m) / (2.0 * a1 * b);
  return std::acos(clamp_unit(u)) + main_alpha - half_pi;
}

double outer_boom_angle(double cl2_m) {
  const double a = outer_side, b = outer_side_b2;
  const double u = (a * a + b * b - cl2_m * cl2_m) / (2.0 * a * b);
  return std::acos(clamp_unit(u)) - outer_beta - outer_gamma;
}

double main_cylinder_length(double theta2_rad) {
  const double a1 = main_side_a1, b = main_side_arm;
  const double included = theta2_rad - main_alpha + half_pi;
  return std::sqrt(std::max(0.0, a1 * a1 + b * b - 2.0 * a1 * b * std::cos(included)));
}

double outer_cylinder_length(double theta3_rad) {
  const double a = outer_side, b = outer_side_b2;
  const double included = theta3_rad + outer_beta + outer_gamma;
  return std::sqrt(std::max(0.0, a * a + b * b - 2.0 * a * b * std::cos(included)));
}

double main_boom_angle_rate_per_length(double cl1_m) {
  const double a1 = main_side_a1, b = main_side_arm;
  const double u = clamp_unit((a1 * a1 + b * b - cl1_m * cl1_m) / (2.0 * a1 * b));
  const double s = std::max(std::sqrt(1.0 - u * u), 1e-9);
  return cl1_m / (a1 * b * s);
}

double outer_boom_angle_rate_per_length(double cl2_m) {
  const double a = outer_side, b = outer_side_b2;
  const double u = clamp_unit((a * a + b * b - cl2_m * cl2_m) / (2.0 * a * b));
  const double s = std::max(std::sqrt(1.0 - u * u), 1e-9);
  return cl2_m / (a * b * s);
}

JointPosition joints_from_actuators(double theta1_rad, double cl1_m, double cl2_m, double cl3_m) {
  return {theta1_rad, main_boom_angle(cl1_m), outer_boom_angle(cl2_m), cl3_m};
}

Eigen::Vector3d tip_in_crane_frame(const CraneGeometry& g, const JointPosition& q) {
  const double phi = q.theta2_rad + q.theta3_rad;
  const double e = g.l3_m + q.d4_m;
  const double rho = -g.a_m + g.l2_m * std::cos(q.theta2_rad) + g.c_m * std::cos(phi) + e * std::sin(phi);
  const double z = g.l0_m + g.l1_m + g.l2_m * std::sin(q.theta2_rad) + g.c_m * std::sin(phi) - e * std::cos(phi);
  return from_boom_plane(rho, z, g.b_m, q.theta1_rad);
}

Eigen::Matrix<double, 3, 4> tip_jacobian(const CraneGeometry& g, const JointPosition& q) {
  const double phi = q.theta2_rad + q.theta3_rad;
  const double e = g.l3_m + q.d4_m;
  const double s2 = std::sin(q.theta2_rad), c2 = std::cos(q.theta2_rad);
  const double sp = std::sin(phi), cp = std::cos(phi);
  const double c1 = std::cos(q.theta1_rad), s1 = std::sin(q.theta1_rad);
  const double rho = -g.a_m + g.l2_m * c2 + g.c_m * cp + e * sp;
  const double drho[3] = {-g.l2_m * s2 - g.c_m * sp + e * cp, -g.c_m * sp + e * cp, sp};
  const double dz[3] = {g.l2_m * c2 + g.c_m * cp + e * sp, g.c_m * cp + e * sp, -cp};
  Eigen::Matrix<double, 3, 4> j;
  j(0, 0) = -(rho * s1 - g.b_m * c1);
  j(1, 0) = rho * c1 + g.b_m * s1;
  j(2, 0) = 0.0;
  for (int k = 0; k < 3; ++k) {
    j(0, k + 1) = drho[k] * c1;
    j(1, k + 1) = drho[k] * s1;
    j(2, k + 1) = dz[k];
  }
  return j;
}

double outreach(const CraneGeometry& g, const JointPosition& q) {
  const Eigen::Vector3d tip = tip_in_crane_frame(g, q);
  return std::hypot(tip.x(), tip.y());
}

LinkCentres link_centres(const CraneGeometry& g, const JointPosition& q) {
  const double phi = q.theta2_rad + q.theta3_rad;
  const double sp = std::sin(phi), cp = std::cos(phi);
  const double z_pivot = g.l0_m + g.l1_m;
  const double rho_knuckle = -g.a_m + g.l2_m * std::cos(q.theta2_rad);
  const double z_knuckle = z_pivot + g.l2_m * std::sin(q.theta2_rad);
  // Start of the outer-boom axis: the knuckle moved by c perpendicular to the outer boom.
  const double rho_k = rho_knuckle + g.c_m * cp;
  const double z_k = z_knuckle + g.c_m * sp;
  LinkCentres out;
  out.column = {0.0, 0.0, 0.5 * z_pivot};
  out.main_boom = from_boom_plane(-g.a_m + 0.5 * g.l2_m * std::cos(q.theta2_rad),
                                  z_pivot + 0.5 * g.l2_m * std::sin(q.theta2_rad), g.b_m, q.theta1_rad);
  const double r_outer = 0.5 * g.l3_m;
  out.outer_boom = from_boom_plane(rho_k + r_outer * sp, z_k - r_outer * cp, g.b_m, q.theta1_rad);
  const double r_tel = g.l3_m + 0.5 * q.d4_m;
  out.telescope = from_boom_plane(rho_k + r_tel * sp, z_k - r_tel * cp, g.b_m, q.theta1_rad);
  return out;
}

}  // namespace marops::models::crane
