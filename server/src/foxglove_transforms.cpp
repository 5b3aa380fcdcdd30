#include "foxglove_transforms.hpp"

#include <algorithm>
#include <optional>

#include <nlohmann/json.hpp>

#include "foxglove_wire.hpp"
#include "marops/config/scene.hpp"
#include "marops/core/math/frames.hpp"

namespace marops::server::foxglove {

using nlohmann::json;

namespace {

std::optional<std::size_t> find(const protocol::Catalogue& catalogue, const std::string& name) {
  const long i = catalogue.find(name);
  if (i < 0) return std::nullopt;
  return static_cast<std::size_t>(i);
}

// All of `names` under `instance`, or nullopt when one is missing.
template <std::size_t N>
std::optional<std::array<std::size_t, N>> find_all(const protocol::Catalogue& catalogue, const std::string& instance,
                                                   const std::array<const char*, N>& names) {
  std::array<std::size_t, N> out{};
  for (std::size_t k = 0; k < N; ++k) {
    const auto i = find(catalogue, instance + "." + names[k]);
    if (!i) return std::nullopt;
    out[k] = *i;
  }
  return out;
}

constexpr std::array<const char*, 6> vessel_names{
    "cgShipMotion.ned.north",        "cgShipMotion.ned.east",         "cgShipMotion.ned.down",
    "cgShipMotion.angularDisplacement.roll", "cgShipMotion.angularDisplacement.pitch", "cgShipMotion.angularDisplacement.yaw"};

Eigen::Quaterniond about_z(double angle) { return Eigen::Quaterniond(Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ())); }
Eigen::Quaterniond about_y(double angle) { return Eigen::Quaterniond(Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitY())); }

json vector_json(const Eigen::Vector3d& v) { return json{{"x", v.x()}, {"y", v.y()}, {"z", v.z()}}; }

}  // namespace

Eigen::Vector3d flu_from_frd(const Eigen::Vector3d& v) { return {v.x(), -v.y(), -v.z()}; }
Eigen::Vector3d enu_from_ned(const Eigen::Vector3d& v) { return {v.y(), v.x(), -v.z()}; }

Eigen::Quaterniond enu_flu_rotation(double roll, double pitch, double yaw) {
  const double euler[3] = {roll, pitch, yaw};
  Eigen::Matrix3d enu_from_ned_axes, frd_from_flu_axes;
  enu_from_ned_axes << 0, 1, 0, 1, 0, 0, 0, 0, -1;
  frd_from_flu_axes << 1, 0, 0, 0, -1, 0, 0, 0, -1;
  const Eigen::Matrix3d r = enu_from_ned_axes * math::rotation_ned_from_body(euler) * frd_from_flu_axes;
  Eigen::Quaterniond q(r);
  q.normalize();
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  return q;
}

FrameTree::FrameTree(const protocol::Catalogue& catalogue, const std::string& vessel_instance,
                     const std::vector<std::string>& cranes) {
  const auto vessel_at = [&](const std::string& instance) -> bool {
    const auto found = find_all(catalogue, instance, vessel_names);
    if (!found) return false;
    vessel_instance_ = instance;
    vessel_ = Vessel{{(*found)[0], (*found)[1], (*found)[2]}, {(*found)[3], (*found)[4], (*found)[5]}};
    return true;
  };
  std::vector<std::string> instances;
  for (const auto& v : catalogue.variables()) {
    const std::string instance = v.name.substr(0, v.name.find('.'));
    if (instances.empty() || instances.back() != instance) {
      if (std::find(instances.begin(), instances.end(), instance) == instances.end()) instances.push_back(instance);
    }
  }
  if (!vessel_instance.empty()) vessel_at(vessel_instance);
  for (std::size_t k = 0; !vessel_ && k < instances.size(); ++k) vessel_at(instances[k]);
  if (!vessel_) return;
  for (const auto& instance : cranes) {
    const auto f = find_all(catalogue, instance, config::scene_crane_variables);
    if (!f) continue;
    const auto& i = *f;
    cranes_.push_back(Crane{instance, i[0], i[1], i[2], i[3], {i[4], i[5], i[6]}, {i[7], i[8], i[9]},
                            {i[10], i[11], i[12]}, {i[13], i[14], i[15]}, i[16], i[17], i[18], i[19], i[20], i[21], i[22]});
  }
}

std::vector<std::string> FrameTree::cranes() const {
  std::vector<std::string> out;
  for (const auto& c : cranes_) out.push_back(c.instance);
  return out;
}

std::vector<Transform> FrameTree::transforms(const std::vector<double>& v) const {
  std::vector<Transform> out;
  if (!vessel_) return out;
  const auto& vs = *vessel_;
  Transform world_vessel{"world", vessel_instance_,
                         enu_from_ned({v[vs.ned[0]], v[vs.ned[1]], v[vs.ned[2]]}),
                         enu_flu_rotation(v[vs.euler[0]], v[vs.euler[1]], v[vs.euler[2]])};
  out.push_back(world_vessel);
  const Eigen::Isometry3d world_from_vessel = Eigen::Translation3d(world_vessel.translation) * world_vessel.rotation;
  for (const auto& c : cranes_) {
    const std::string& n = c.instance;
    // The mount relative to the CG, both given rel AP/BL (x forward, y starboard, z up): FLU = (dx, -dy, dz).
    const Eigen::Vector3d mount(v[c.mount[0]] - v[c.cg[0]], -(v[c.mount[1]] - v[c.cg[1]]), v[c.mount[2]] - v[c.cg[2]]);
    const double theta1 = v[c.slew], theta2 = v[c.main_boom], theta3 = v[c.outer_boom], d4 = v[c.telescope];
    const std::vector<Transform> chain{
        {vessel_instance_, n + "/base", mount, Eigen::Quaterniond::Identity()},
        {n + "/base", n + "/slew", Eigen::Vector3d::Zero(), about_z(theta1)},
        // Booms rise with positive angles: a rotation about -y in the slewed frame (x forward, z up).
        {n + "/slew", n + "/main_boom", Eigen::Vector3d(-v[c.a], -v[c.b], v[c.l0] + v[c.l1]), about_y(-theta2)},
        {n + "/main_boom", n + "/outer_boom", Eigen::Vector3d(v[c.l2], 0, 0), about_y(-theta3)},
        // The telescope runs along the outer boom's -z from the knuckle's offset c.
        {n + "/outer_boom", n + "/tip", Eigen::Vector3d(v[c.c], 0, -(v[c.l3] + d4)), Eigen::Quaterniond::Identity()}};
    Eigen::Isometry3d world_from_tip = world_from_vessel;
    for (const auto& t : chain) {
      world_from_tip = world_from_tip * (Eigen::Translation3d(t.translation) * t.rotation);
      out.push_back(t);
    }
    const Eigen::Vector3d load_world = enu_from_ned({v[c.load_ned[0]], v[c.load_ned[1]], v[c.load_ned[2]]});
    out.push_back({n + "/tip", n + "/payload", world_from_tip.inverse() * load_world, Eigen::Quaterniond::Identity()});
  }
  return out;
}

std::string FrameTree::encode(const std::vector<double>& values, std::uint64_t time_ns) const {
  json list = json::array();
  const json stamp = time_json(time_ns);
  for (const auto& t : transforms(values)) {
    list.push_back({{"timestamp", stamp},
                    {"parent_frame_id", t.parent},
                    {"child_frame_id", t.child},
                    {"translation", vector_json(t.translation)},
                    {"rotation", {{"x", t.rotation.x()}, {"y", t.rotation.y()}, {"z", t.rotation.z()}, {"w", t.rotation.w()}}}});
  }
  return json{{"transforms", std::move(list)}}.dump();
}

const std::string& FrameTree::schema() {
  static const std::string text = [] {
    const json number{{"type", "number"}};
    const json time{{"type", "object"},
                    {"properties", {{"sec", {{"type", "integer"}, {"minimum", 0}}},
                                    {"nsec", {{"type", "integer"}, {"minimum", 0}, {"maximum", 999999999}}}}},
                    {"required", {"sec", "nsec"}}};
    const json vector{{"type", "object"}, {"properties", {{"x", number}, {"y", number}, {"z", number}}},
                      {"required", {"x", "y", "z"}}};
    const json quaternion{{"type", "object"},
                          {"properties", {{"x", number}, {"y", number}, {"z", number}, {"w", number}}},
                          {"required", {"x", "y", "z", "w"}}};
    const json transform{
        {"type", "object"},
        {"description", "the pose of the child frame in the parent frame: translation of its origin, then rotation"},
        {"properties", {{"timestamp", time},
                        {"parent_frame_id", {{"type", "string"}}},
                        {"child_frame_id", {{"type", "string"}}},
                        {"translation", vector},
                        {"rotation", quaternion}}},
        {"required", {"timestamp", "parent_frame_id", "child_frame_id", "translation", "rotation"}}};
    return json{{"title", "foxglove.FrameTransforms"},
                {"description", "the frame tree of one step: world (ENU) -> vessel (FLU) -> crane links -> payload"},
                {"type", "object"},
                {"properties", {{"transforms", {{"type", "array"}, {"items", transform}}}}},
                {"required", {"transforms"}}}
        .dump();
  }();
  return text;
}

}  // namespace marops::server::foxglove
