#pragma once
// Kinematics of the Palfinger PK 65002 M knuckle-boom crane after the public Gunnerus co-simulation crane model
// (docs/models/crane.md, shared/design/physics.md).
//
// Joints: slew theta1 (rad), main boom theta2 (rad, from cylinder length cl1), outer boom theta3 (rad, relative to the
// main boom, from cylinder length cl2), telescope extension d4 = cl3 (m).
// Crane frame: origin on the slew axis at the crane mount, x forward, y to PORT, z up (right-handed); theta1 = 0 points
// the boom forward, theta1 = -pi/2 to starboard. Ship axes used for positions relative to AP/BL: x forward from the aft
// perpendicular, y to starboard from the centreline, z up from the baseline (so y_ship = -y_crane).
//
// Closed form of the tip (physics.md), with rho the radial distance in the boom plane:
//   rho = -a + l2 cos(theta2) + c cos(theta2 + theta3) + (l3 + d4) sin(theta2 + theta3)
//   x = rho cos(theta1) + b sin(theta1),  y = rho sin(theta1) - b cos(theta1)
//   z = l0 + l1 + l2 sin(theta2) + c sin(theta2 + theta3) - (l3 + d4) cos(theta2 + theta3)
#include <Eigen/Dense>

#include "marops/models/crane/crane_geometry.hpp"

namespace marops::models::crane {

struct JointPosition {
  double theta1_rad = 0.0;
  double theta2_rad = 0.0;
  double theta3_rad = 0.0;
  double d4_m = 0.0;
};

// Cylinder lengths -> joint angles (law of cosines; cylinder mounting geometry of the public model, fixed).
double main_boom_angle(double cl1_m);
double outer_boom_angle(double cl2_m);
// Inverses (joint angle -> cylinder length). Valid inside the cylinders' reach.
double main_cylinder_length(double theta2_rad);
double outer_cylinder_length(double theta3_rad);
// d theta / d cylinder length (rad/m), > 0 inside the strokes.
double main_boom_angle_rate_per_length(double cl1_m);
double outer_boom_angle_rate_per_length(double cl2_m);

// (theta1, cl1, cl2, cl3) -> joints.
JointPosition joints_from_actuators(double theta1_rad, double cl1_m, double cl2_m, double cl3_m);

// Tip in the crane frame (closed form above).
Eigen::Vector3d tip_in_crane_frame(const CraneGeometry& g, const JointPosition& q);
// d tip / d (theta1, theta2, theta3, d4) in the crane frame.
Eigen::Matrix<double, 3, 4> tip_jacobian(const CraneGeometry& g, const JointPosition& q);
// Horizontal distance of the tip from the slew axis (m).
double outreach(const CraneGeometry& g, const JointPosition& q);

// Centres of gravity of the four links in the crane frame: column (on the slew axis at half height), main boom (middle
// of pivot-knuckle), outer boom (middle of its axis from the knuckle offset point to the telescope root), telescope
// (middle of the extended part, moves with d4).
struct LinkCentres {
  Eigen::Vector3d column, main_boom, outer_boom, telescope;
};
LinkCentres link_centres(const CraneGeometry& g, const JointPosition& q);

// Crane frame <-> ship axes relative to AP/BL, given the mount (x rel AP, y rel CL to starboard, z rel BL).
inline Eigen::Vector3d crane_to_ship(const Eigen::Vector3d& p_crane, const Eigen::Vector3d& mount_ship) {
  return {mount_ship.x() + p_crane.x(), mount_ship.y() - p_crane.y(), mount_ship.z() + p_crane.z()};
}

}  // namespace marops::models::crane
