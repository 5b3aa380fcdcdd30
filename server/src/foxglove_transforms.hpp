#pragma once
// The frame tree marops serve publishes as foxglove.FrameTransforms (docs/foxglove.md, "Frames"), from numbers the
// telemetry already carries (no physics here: each transform is the model's own output re-expressed in Foxglove's
// axes). Which instances take part is found in the catalogue, never by a model's name:
//   - the vessel: the scene's hull instance (scenario `scene.hull.instance`), or else the first instance with the
//     outputs cgShipMotion.ned.{north,east,down} and cgShipMotion.angularDisplacement.{roll,pitch,yaw};
//   - the cranes: the instances the scenario names (`scene.crane.instance`), read through the variables the scenario
//     loader checked them for (config::scene_crane_variables: the joints slewAngle, mainBoomAngle, outerBoomAngle,
//     telescopeExtension, the mount input_{x_rel_ap,y_rel_cl,z_rel_bl} and the vessel CG it is told
//     input_cg_{x_rel_ap,y_rel_cl,z_rel_bl}, tipPosition[1..3], loadPosition[1..3], the links a, b, c, l0..l3;
//     docs/models/crane.md, "Kinematics"). No crane is found by its variables alone.
// Axes: "world" is x east, y north, z up (ENU; the NED origin); the vessel frame is its body at the CG with x forward,
// y to port, z up (FLU, Fossen's body axes turned 180 degrees about x); the crane frames are the crane's own (x forward,
// y port, z up at the mount), then slewed, then along each boom. The payload frame is placed where the crane's
// loadPosition says, relative to the tip.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "marops/protocol/catalogue.hpp"

namespace marops::server::foxglove {

struct Transform {
  std::string parent, child;
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
};

class FrameTree {
 public:
  FrameTree() = default;
  // vessel_instance: the scene hull's instance, or empty (then the first with the vessel's outputs); cranes: the
  // scene's crane instances (one lacking a variable, which the loader refuses, is left out).
  FrameTree(const protocol::Catalogue& catalogue, const std::string& vessel_instance,
            const std::vector<std::string>& cranes = {});

  bool empty() const { return !vessel_; }
  const std::string& vessel_frame() const { return vessel_instance_; }
  // The crane instances found (each has frames "<instance>/base", "/slew", "/main_boom", "/outer_boom", "/tip",
  // "/payload").
  std::vector<std::string> cranes() const;
  // Every transform of one frame (parent before child).
  std::vector<Transform> transforms(const std::vector<double>& values) const;
  // The foxglove.FrameTransforms message of one frame.
  std::string encode(const std::vector<double>& values, std::uint64_t time_ns) const;
  static const std::string& schema();

 private:
  struct Vessel {
    std::array<std::size_t, 3> ned;
    std::array<std::size_t, 3> euler;
  };
  struct Crane {
    std::string instance;
    std::size_t slew, main_boom, outer_boom, telescope;
    std::array<std::size_t, 3> mount, cg, tip_ned, load_ned;
    std::size_t a, b, c, l0, l1, l2, l3;
  };
  std::string vessel_instance_;
  std::optional<Vessel> vessel_;
  std::vector<Crane> cranes_;
};

// Body axes (x forward, y starboard, z down) to Foxglove's (x forward, y port, z up), and NED to ENU.
Eigen::Vector3d flu_from_frd(const Eigen::Vector3d& v);
Eigen::Vector3d enu_from_ned(const Eigen::Vector3d& v);
// The orientation of the FLU body in ENU world axes for zyx Euler angles (roll, pitch, yaw) of the FRD body in NED.
Eigen::Quaterniond enu_flu_rotation(double roll, double pitch, double yaw);

}  // namespace marops::server::foxglove
