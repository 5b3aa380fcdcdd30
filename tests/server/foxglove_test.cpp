// The foxglove.websocket.v1 side without sockets (server/src/foxglove_*.hpp): the binary framing byte by byte, the
// component messages and their schemas, the frame tree against the crane's published kinematics
// (docs/models/crane.md), the scene; the session rules are in foxglove_session_test.cpp.
#include <gtest/gtest.h>

#include <cmath>

#include <nlohmann/json.hpp>

#include "foxglove_component.hpp"
#include "foxglove_scene.hpp"
#include "foxglove_test_support.hpp"
#include "foxglove_transforms.hpp"
#include "foxglove_wire.hpp"
#include "marops/core/math/constants.hpp"
#include "marops/core/math/frames.hpp"

namespace marops::server {
namespace {

using nlohmann::json;
namespace fg = foxglove;

using foxglove_test::variable;

// ---- binary framing ----

TEST(FoxgloveWire, MessageDataIsOpcodeSubscriptionTimestampPayloadLittleEndian) {
  const std::string frame = fg::message_data(0x01020304u, 0x1122334455667788ull, "{}");
  ASSERT_EQ(frame.size(), 1u + 4u + 8u + 2u);
  const std::string expected_header("\x01\x04\x03\x02\x01\x88\x77\x66\x55\x44\x33\x22\x11", 13);
  EXPECT_EQ(frame.substr(0, 13), expected_header);
  EXPECT_EQ(frame.substr(13), "{}");
}

TEST(FoxgloveWire, TimeFrameIsOpcodeTwoAndNanoseconds) {
  const std::string frame = fg::time_frame(1500000000ull);  // 1.5 s
  ASSERT_EQ(frame.size(), 9u);
  EXPECT_EQ(frame[0], '\x02');
  EXPECT_EQ(fg::read_u64(frame, 1), 1500000000ull);
}

TEST(FoxgloveWire, ClientBinaryFramesDecodeOrAreRefusedWithAReason) {
  std::string publish("\x01", 1);
  fg::append_u32(publish, 7);
  publish += "{\"x\":1}";
  const auto p = fg::decode_client_binary(publish);
  EXPECT_EQ(p.opcode, fg::ClientOpcode::message_data);
  EXPECT_EQ(p.channel_or_service_id, 7u);
  EXPECT_EQ(p.payload, "{\"x\":1}");

  std::string call("\x02", 1);
  fg::append_u32(call, 3);
  fg::append_u32(call, 99);
  fg::append_u32(call, 4);
  call += "json{}";
  const auto c = fg::decode_client_binary(call);
  EXPECT_EQ(c.opcode, fg::ClientOpcode::service_call_request);
  EXPECT_EQ(c.channel_or_service_id, 3u);
  EXPECT_EQ(c.call_id, 99u);
  EXPECT_EQ(c.encoding, "json");
  EXPECT_EQ(c.payload, "{}");

  EXPECT_THROW(fg::decode_client_binary(""), std::invalid_argument);
  EXPECT_THROW(fg::decode_client_binary(std::string("\x01\x00", 2)), std::invalid_argument);
  std::string overrun = call.substr(0, 9);
  fg::append_u32(overrun, 1000);  // an encoding longer than the frame
  EXPECT_THROW(fg::decode_client_binary(overrun), std::invalid_argument);
  EXPECT_THROW(fg::decode_client_binary(std::string("\x09\x00\x00\x00\x00", 5)), std::invalid_argument);
}

TEST(FoxgloveWire, TokenComesFromTheQueryPercentDecoded) {
  EXPECT_EQ(fg::query_parameter("/?token=a%20b+c", "token"), std::optional<std::string>("a b c"));
  EXPECT_EQ(fg::query_parameter("/ws?x=1&token=s3cr%2Ft", "token"), std::optional<std::string>("s3cr/t"));
  EXPECT_EQ(fg::query_parameter("/?tokens=1", "token"), std::nullopt);
  EXPECT_EQ(fg::query_parameter("/", "token"), std::nullopt);
}

// ---- component messages ----

protocol::Catalogue component_catalogue() {
  return protocol::Catalogue(std::vector<protocol::VariableInfo>{
      variable("ship.cgShipMotion.ned.north", Causality::output, VariableType::real, "m"),
      variable("ship.cgShipMotion.ned.east", Causality::output, VariableType::real, "m"),
      variable("ship.tip[1]", Causality::output),
      variable("ship.tip[2]", Causality::output),
      variable("ship.gap[1]", Causality::output),
      variable("ship.gap[3]", Causality::output),
      variable("ship.overload", Causality::output, VariableType::boolean),
      variable("ship.count", Causality::output, VariableType::integer),
      variable("ship.tip", Causality::output),  // collides with the array: keeps its full name
      variable("ship.setpoint", Causality::input),
      variable("other.y", Causality::output)});
}

TEST(FoxgloveComponent, OutputsNestByNameWithArraysFromZero) {
  const auto catalogue = component_catalogue();
  const auto instances = fg::instance_outputs(catalogue);
  ASSERT_EQ(instances.size(), 2u);
  EXPECT_EQ(instances[0].instance, "ship");
  EXPECT_EQ(instances[0].indices.size(), 9u);  // not the input
  const fg::ComponentMessage message(catalogue, instances[0].indices, "ship");
  std::vector<double> values{1.5, -2.0, 10.0, 20.0, 5.0, 6.0, 1.0, 42.0, 7.0, 0.0, 0.0};
  const json m = json::parse(message.encode(values, 2500000000ull));
  EXPECT_EQ(m["timestamp"], (json{{"sec", 2}, {"nsec", 500000000}}));
  EXPECT_EQ(m["cgShipMotion"]["ned"]["north"], 1.5);
  EXPECT_EQ(m["cgShipMotion"]["ned"]["east"], -2.0);
  EXPECT_EQ(m["tip"], (json{10.0, 20.0}));
  EXPECT_EQ(m["gap"], (json{{"1", 5.0}, {"3", 6.0}}));  // a gap: object keys
  EXPECT_EQ(m["overload"], true);
  EXPECT_EQ(m["count"], 42);
  EXPECT_EQ(m["ship.tip"], 7.0);
  values[0] = std::nan("");
  EXPECT_TRUE(json::parse(message.encode(values, 0))["cgShipMotion"]["ned"]["north"].is_null());
}

TEST(FoxgloveComponent, SchemaNamesTypesAndUnits) {
  const auto catalogue = component_catalogue();
  const fg::ComponentMessage message(catalogue, fg::instance_outputs(catalogue)[0].indices, "ship");
  const json s = json::parse(message.schema());
  EXPECT_EQ(s["type"], "object");
  const json& north = s["properties"]["cgShipMotion"]["properties"]["ned"]["properties"]["north"];
  EXPECT_EQ(north["type"], "number");
  EXPECT_NE(north["description"].get<std::string>().find("[m]"), std::string::npos);
  EXPECT_EQ(s["properties"]["tip"]["type"], "array");
  EXPECT_EQ(s["properties"]["tip"]["minItems"], 2);
  EXPECT_EQ(s["properties"]["overload"]["type"], "boolean");
  EXPECT_EQ(s["properties"]["count"]["type"], "integer");
  EXPECT_EQ(s["properties"]["timestamp"]["type"], "object");
  for (const auto& key : {"cgShipMotion", "tip", "gap", "overload", "count", "ship.tip", "timestamp"}) {
    EXPECT_NE(std::find(s["required"].begin(), s["required"].end(), key), s["required"].end()) << key;
  }
}

// ---- frames ----

struct CraneCase {
  std::vector<protocol::VariableInfo> variables;
  std::vector<double> values;
  void add(const std::string& name, double value, Causality causality = Causality::output) {
    variables.push_back(variable(name, causality));
    values.push_back(value);
  }
};

// A vessel "v" and a crane "k" in a posture, with tip and payload positions as the crane would publish them.
CraneCase crane_case(double roll, double pitch, double yaw) {
  CraneCase c;
  c.add("v.cgShipMotion.ned.north", 10.0);
  c.add("v.cgShipMotion.ned.east", -4.0);
  c.add("v.cgShipMotion.ned.down", 0.3);
  c.add("v.cgShipMotion.angularDisplacement.roll", roll);
  c.add("v.cgShipMotion.angularDisplacement.pitch", pitch);
  c.add("v.cgShipMotion.angularDisplacement.yaw", yaw);
  c.add("k.slewAngle", -0.9);
  c.add("k.mainBoomAngle", 0.3);
  c.add("k.outerBoomAngle", 0.8);
  c.add("k.telescopeExtension", 2.5);
  c.add("k.input_x_rel_ap", 5.517, Causality::input);
  c.add("k.input_y_rel_cl", 3.0, Causality::input);
  c.add("k.input_z_rel_bl", 6.624, Causality::input);
  c.add("k.input_cg_x_rel_ap", 14.0, Causality::input);
  c.add("k.input_cg_y_rel_cl", 0.0, Causality::input);
  c.add("k.input_cg_z_rel_bl", 3.7, Causality::input);
  for (int i = 1; i <= 3; ++i) c.add("k.tipPosition[" + std::to_string(i) + "]", 0.0);
  for (int i = 1; i <= 3; ++i) c.add("k.loadPosition[" + std::to_string(i) + "]", 0.0);
  const double a = 0.38, b = 0.1, cc = 0.3, l0 = 1.0, l1 = 1.2, l2 = 4.5, l3 = 4.68;
  for (const auto& [name, value] : std::vector<std::pair<std::string, double>>{
           {"a", a}, {"b", b}, {"c", cc}, {"l0", l0}, {"l1", l1}, {"l2", l2}, {"l3", l3}}) {
    c.add("k." + name, value, Causality::parameter);
  }
  return c;
}

// The tip rel AP/BL from the kinematics of docs/models/crane.md (an independent statement of the same geometry).
Eigen::Vector3d tip_ship_from_docs(const std::vector<double>& v) {
  const double t1 = v[6], t2 = v[7], t3 = v[8], d4 = v[9];
  const double a = v[22], b = v[23], c = v[24], l0 = v[25], l1 = v[26], l2 = v[27], l3 = v[28];
  const double phi = t2 + t3;
  const double rho = -a + l2 * std::cos(t2) + c * std::cos(phi) + (l3 + d4) * std::sin(phi);
  const double x = rho * std::cos(t1) + b * std::sin(t1), y = rho * std::sin(t1) - b * std::cos(t1);
  const double z = l0 + l1 + l2 * std::sin(t2) + c * std::sin(phi) - (l3 + d4) * std::cos(phi);
  return {v[10] + x, v[11] - y, v[12] + z};  // p_ship = mount + (x_c, -y_c, z_c)
}

Eigen::Isometry3d pose_of(const std::vector<fg::Transform>& transforms, const std::string& child) {
  for (const auto& t : transforms) {
    if (t.child == child) return pose_of(transforms, t.parent) * (Eigen::Translation3d(t.translation) * t.rotation);
  }
  return Eigen::Isometry3d::Identity();  // "world"
}

TEST(FoxgloveFrames, VesselAxesAreEnuAndFlu) {
  // Heading east (yaw 90 deg): forward is world x (east), port is world y (north). Heading north: forward is y.
  const Eigen::Quaterniond east = fg::enu_flu_rotation(0, 0, math::pi / 2);
  EXPECT_NEAR((east * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitX()).norm(), 0.0, 1e-12);
  EXPECT_NEAR((east * Eigen::Vector3d::UnitY() - Eigen::Vector3d::UnitY()).norm(), 0.0, 1e-12);
  const Eigen::Quaterniond north = fg::enu_flu_rotation(0, 0, 0);
  EXPECT_NEAR((north * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm(), 0.0, 1e-12);
  // Positive roll puts starboard down, so port (FLU y) rises.
  const Eigen::Quaterniond rolled = fg::enu_flu_rotation(0.2, 0, 0);
  EXPECT_GT((rolled * Eigen::Vector3d::UnitY()).z(), 0.19);
  EXPECT_EQ(fg::enu_from_ned({1, 2, 3}), Eigen::Vector3d(2, 1, -3));
}

TEST(FoxgloveFrames, ChainPlacesTheTipWhereTheCraneKinematicsDoAndThePayloadAtItsPosition) {
  CraneCase c = crane_case(0.05, -0.02, 1.1);
  const Eigen::Vector3d tip_ship = tip_ship_from_docs(c.values);
  // The tip and payload NED positions as the crane computes them: vessel position + R(euler) * lever.
  const Eigen::Vector3d lever_frd(tip_ship.x() - c.values[13], tip_ship.y() - c.values[14], -(tip_ship.z() - c.values[15]));
  const double euler[3] = {c.values[3], c.values[4], c.values[5]};
  const Eigen::Vector3d tip_ned = Eigen::Vector3d(c.values[0], c.values[1], c.values[2]) + math::rotation_ned_from_body(euler) * lever_frd;
  const Eigen::Vector3d load_ned = tip_ned + Eigen::Vector3d(0.4, -0.2, 7.5);
  for (int k = 0; k < 3; ++k) {
    c.values[16 + k] = tip_ned[k];
    c.values[19 + k] = load_ned[k];
  }
  const protocol::Catalogue catalogue(c.variables);
  // Without the scene's crane entry there is only the vessel: no crane is found by its variables.
  const fg::FrameTree vessel_only(catalogue, "");
  EXPECT_TRUE(vessel_only.cranes().empty());
  EXPECT_EQ(vessel_only.transforms(c.values).size(), 1u);
  const fg::FrameTree tree(catalogue, "", {"k"});
  ASSERT_FALSE(tree.empty());
  EXPECT_EQ(tree.vessel_frame(), "v");
  ASSERT_EQ(tree.cranes(), std::vector<std::string>{"k"});
  EXPECT_TRUE(fg::FrameTree(catalogue, "", {"v"}).cranes().empty()) << "an instance without the crane's variables";
  const auto transforms = tree.transforms(c.values);
  ASSERT_EQ(transforms.size(), 7u);  // world->v, base, slew, main, outer, tip, payload
  // Rounding only: a few operations on metre-sized numbers (1e-9 m is far below any motion).
  const Eigen::Vector3d tip_world = pose_of(transforms, "k/tip").translation();
  EXPECT_NEAR((tip_world - fg::enu_from_ned(tip_ned)).norm(), 0.0, 1e-9);
  const Eigen::Vector3d tip_vessel = (pose_of(transforms, "v").inverse() * pose_of(transforms, "k/tip")).translation();
  const Eigen::Vector3d expected_vessel(tip_ship.x() - c.values[13], -(tip_ship.y() - c.values[14]), tip_ship.z() - c.values[15]);
  EXPECT_NEAR((tip_vessel - expected_vessel).norm(), 0.0, 1e-9);
  EXPECT_NEAR((pose_of(transforms, "k/payload").translation() - fg::enu_from_ned(load_ned)).norm(), 0.0, 1e-9);
  const json m = json::parse(tree.encode(c.values, 10));
  EXPECT_EQ(m["transforms"].size(), 7u);
  EXPECT_EQ(m["transforms"][0]["parent_frame_id"], "world");
}

TEST(FoxgloveScene, HullOnceAsTrianglesInTheVesselFrameAndCraneLinksInTheirFrames) {
  CraneCase c = crane_case(0.0, 0.0, 0.0);
  const protocol::Catalogue catalogue(c.variables);
  const fg::FrameTree tree(catalogue, "v", {"k"});
  SceneHull hull;
  hull.instance = "v";
  hull.vertices = {{{0, 0, 0}}, {{1, 2, 3}}, {{0, 1, 0}}};
  hull.triangles = {{{0, 1, 2}}};
  const fg::SceneBuilder scene(tree, hull);
  const json first = json::parse(scene.encode(c.values, 5, true));
  ASSERT_FALSE(first["entities"].empty());
  const json& h = first["entities"][0];
  EXPECT_EQ(h["id"], "hull");
  EXPECT_EQ(h["frame_id"], "v");
  EXPECT_EQ(h["timestamp"], (json{{"sec", 0}, {"nsec", 5}}));
  const json& triangles = h["triangles"][0];
  EXPECT_EQ(triangles["indices"], (json{0, 1, 2}));
  // Body axes (y starboard, z down) to the vessel frame (y port, z up).
  EXPECT_EQ(triangles["points"][1], (json{{"x", 1.0}, {"y", -2.0}, {"z", -3.0}}));
  const json later = json::parse(scene.encode(c.values, 6, false));
  std::vector<std::string> ids, frames;
  for (const auto& e : later["entities"]) {
    ids.push_back(e["id"]);
    frames.push_back(e["frame_id"]);
    EXPECT_TRUE(e["frame_locked"].get<bool>());
  }
  EXPECT_EQ(ids, (std::vector<std::string>{"k/column", "k/main_boom", "k/outer_boom", "k/wire_and_payload"}));
  EXPECT_EQ(frames, (std::vector<std::string>{"k/slew", "k/main_boom", "k/outer_boom", "k/payload"}));
  // The main boom's line runs from its pivot to the knuckle: l2 along its x.
  EXPECT_EQ(later["entities"][1]["lines"][0]["points"][1]["x"], c.values[27]);
  // Another instance's hull is not drawn in this vessel's frame.
  hull.instance = "other";
  EXPECT_EQ(json::parse(fg::SceneBuilder(tree, hull).encode(c.values, 5, true))["entities"].size(), 4u);
  // A scenario without scene.crane: the hull, no crane primitives.
  hull.instance = "v";
  const fg::FrameTree no_crane(catalogue, "v");
  const json hull_only = json::parse(fg::SceneBuilder(no_crane, hull).encode(c.values, 5, true));
  ASSERT_EQ(hull_only["entities"].size(), 1u);
  EXPECT_EQ(hull_only["entities"][0]["id"], "hull");
  EXPECT_TRUE(json::parse(fg::SceneBuilder(no_crane, hull).encode(c.values, 6, false))["entities"].empty());
}

TEST(FoxgloveFrames, NoVesselNoTree) {
  const protocol::Catalogue catalogue(std::vector<protocol::VariableInfo>{variable("plant.y", Causality::output)});
  EXPECT_TRUE(fg::FrameTree(catalogue, "").empty());
}

}  // namespace
}  // namespace marops::server
