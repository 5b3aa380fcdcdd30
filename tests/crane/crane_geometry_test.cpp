// The crane's geometry block (crane_geometry.hpp): Crane and TipController declare the same parameters (names, units,
// ranges, start values) through one helper, both refuse an inverted stroke the same way, and the scenario data give
// the block's values once to the tip controller and identically to the crane.
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "marops/core/error.hpp"
#include "marops/models/crane/compensation.hpp"
#include "marops/models/crane/crane.hpp"

namespace mc = marops::models::crane;

namespace {

const std::vector<std::string> block = {"a",       "b",       "c",       "l0",      "l1",
                                        "l2",      "l3",      "cl1_min", "cl1_max", "cl2_min",
                                        "cl2_max", "cl3_min", "cl3_max", "slew_speed_max",
                                        "cylinder_speed_max[1]", "cylinder_speed_max[2]", "cylinder_speed_max[3]"};

nlohmann::json read(const std::string& relative) {
  std::ifstream in(std::string(MAROPS_SOURCE_DIR) + "/" + relative);
  EXPECT_TRUE(in.good()) << relative;
  return nlohmann::json::parse(in);
}

}  // namespace

TEST(CraneGeometry, CraneAndTipControllerDeclareTheSameBlock) {
  mc::Crane crane;
  mc::TipController controller;
  for (const auto& name : block) {
    const auto* a = crane.description().find(name);
    const auto* b = controller.description().find(name);
    ASSERT_NE(a, nullptr) << name;
    ASSERT_NE(b, nullptr) << name;
    EXPECT_EQ(a->causality, marops::Causality::parameter) << name;
    EXPECT_EQ(b->causality, marops::Causality::parameter) << name;
    EXPECT_EQ(a->unit, b->unit) << name;
    EXPECT_EQ(a->description, b->description) << name;
    EXPECT_EQ(a->start_real, b->start_real) << name;
    EXPECT_EQ(a->min, b->min) << name;
    EXPECT_EQ(a->max, b->max) << name;
  }
}

TEST(CraneGeometry, BothRefuseAnInvertedStroke) {
  for (int which = 0; which < 2; ++which) {
    std::unique_ptr<marops::NativeComponent> c;
    if (which == 0) {
      c = std::make_unique<mc::Crane>();
    } else {
      c = std::make_unique<mc::TipController>();
    }
    marops::SetupContext context;
    context.instance_name = "x";
    c->setup(context);
    const marops::value_ref lo = c->description().find("cl2_min")->reference;
    const double v = 1.95;  // above cl2_max = 1.9
    c->set_real(&lo, 1, &v);
    try {
      c->initialize();
      FAIL() << "inverted stroke accepted";
    } catch (const marops::Error& e) {
      const std::string type = which == 0 ? "Crane" : "TipController";
      EXPECT_EQ(std::string(e.what()), "x (" + type + "): parameter 'cl2_min' must be < cl2_max");
    }
  }
}

TEST(CraneGeometry, TheBlockLivesInOneFileThatCraneAndTipControllerBothRead) {
  const auto geometry = read("scenarios/parameters/palfinger_pk65002_geometry.json").at("parameters");
  const auto crane = read("scenarios/parameters/palfinger_pk65002.json").at("parameters");
  // The geometry file holds exactly the block (arrays count once per element), and the crane's own file none of it.
  std::size_t values = 0;
  for (const auto& [key, value] : geometry.items()) {
    values += value.is_array() ? value.size() : 1;
    EXPECT_FALSE(crane.contains(key)) << key << ": palfinger_pk65002.json repeats the geometry block";
  }
  EXPECT_EQ(values, block.size());
  // The crane lists the geometry file first, the tip controller takes it as its set; neither repeats a value.
  const auto scenario = read("scenarios/gunnerus_crane.json");
  int found = 0;
  for (const auto& c : scenario.at("components")) {
    if (c.at("type") == "TipController") {
      ++found;
      EXPECT_EQ(c.at("parameter_set"), "parameters/palfinger_pk65002_geometry.json");
    } else if (c.at("type") == "Crane") {
      ++found;
      EXPECT_EQ(c.at("parameter_set"), nlohmann::json::array({"parameters/palfinger_pk65002_geometry.json",
                                                               "parameters/palfinger_pk65002.json"}));
    } else {
      continue;
    }
    if (c.contains("parameters")) {
      for (const auto& [key, value] : c.at("parameters").items()) EXPECT_FALSE(geometry.contains(key)) << key;
    }
  }
  EXPECT_EQ(found, 2);
}
