#pragma once
// The crane's geometry block: what every component that computes the crane's kinematics needs (Crane and
// TipController), with one declaration helper so that names, units, ranges and defaults are written once.
//   a, b, c, l0, l1, l2, l3                       link dimensions (m; see crane_kinematics.hpp)
//   cl1_min, cl1_max .. cl3_min, cl3_max          cylinder strokes (m)
//   slew_speed_max (rad/s), cylinder_speed_max[1..3] (m/s)   actuator speed limits
// Defaults: the public Gunnerus crane model. A scenario gives the values once, in a parameter set that both instances
// read (scenarios/parameters/palfinger_pk65002_geometry.json).
#include <array>
#include <string>

namespace marops::models::crane {

struct CraneGeometry {
  double a_m = 0.38;   // main-boom pivot behind the slew axis
  double b_m = -0.6;   // lateral offset of the boom plane
  double c_m = -0.5;   // offset of the outer-boom axis from the knuckle (perpendicular to the outer boom)
  double l0_m = 0.0;   // pedestal height
  double l1_m = 2.0;   // column height to the main-boom pivot
  double l2_m = 1.85;  // main boom, pivot to knuckle
  double l3_m = 2.0;   // outer boom, knuckle axis to the telescope root
};

struct CraneGeometryParameters {
  CraneGeometry links;
  std::array<double, 3> stroke_min_m{1.1, 1.2, 1.5};
  std::array<double, 3> stroke_max_m{1.8, 1.9, 11.5};
  double slew_speed_max = 0.2;                              // rad/s
  std::array<double, 3> cylinder_speed_max{0.1, 0.1, 0.5};  // m/s
};

// Declares the block's parameters through declare(name, member, unit, description), which declares a real parameter
// and returns the component's VariableBuilder (a lambda around NativeComponent::real with Causality::parameter).
template <class Declare>
void declare_crane_geometry(CraneGeometryParameters& p, Declare&& declare) {
  declare("a", &p.links.a_m, "m", "main-boom pivot behind the slew axis");
  declare("b", &p.links.b_m, "m", "lateral offset of the boom plane");
  declare("c", &p.links.c_m, "m", "outer-boom axis offset from the knuckle");
  declare("l0", &p.links.l0_m, "m", "pedestal height").min(0.0);
  declare("l1", &p.links.l1_m, "m", "column height to the main-boom pivot").min(0.0);
  declare("l2", &p.links.l2_m, "m", "main boom length").min(0.1);
  declare("l3", &p.links.l3_m, "m", "outer boom length to the telescope root").min(0.1);
  declare("cl1_min", &p.stroke_min_m[0], "m", "main-boom cylinder, shortest").range(1.0, 1.95);
  declare("cl1_max", &p.stroke_max_m[0], "m", "main-boom cylinder, longest").range(1.0, 1.95);
  declare("cl2_min", &p.stroke_min_m[1], "m", "outer-boom cylinder, shortest").range(1.1, 2.0);
  declare("cl2_max", &p.stroke_max_m[1], "m", "outer-boom cylinder, longest").range(1.1, 2.0);
  declare("cl3_min", &p.stroke_min_m[2], "m", "telescope, shortest").min(0.0);
  declare("cl3_max", &p.stroke_max_m[2], "m", "telescope, longest").min(0.0);
  declare("slew_speed_max", &p.slew_speed_max, "rad/s", "slew speed limit").min(1e-6);
  for (std::size_t i = 0; i < 3; ++i) {
    declare("cylinder_speed_max[" + std::to_string(i + 1) + "]", &p.cylinder_speed_max[i], "m/s",
            "speed limits of cylinders 1..3")
        .min(1e-6);
  }
}

// Calls fail(name, what) for a combination the per-parameter ranges cannot express: each stroke's min below its max.
template <class Fail>
void check_crane_geometry(const CraneGeometryParameters& p, Fail&& fail) {
  for (std::size_t i = 0; i < 3; ++i) {
    const std::string n = "cl" + std::to_string(i + 1);
    if (!(p.stroke_min_m[i] < p.stroke_max_m[i])) fail(n + "_min", "must be < " + n + "_max");
  }
}

}  // namespace marops::models::crane
