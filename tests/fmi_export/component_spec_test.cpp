// resources/marops_component.json: every kind of value passes exactly; the instance seed is the scenario loader's.
#include <gtest/gtest.h>

#include "marops/core/error.hpp"
#include "marops/fmi_export/component_spec.hpp"

namespace {

using namespace marops;

TEST(FmiExportSpec, EveryValueRoundTripsExactly) {
  fmi_export::ComponentSpec spec;
  spec.type = "MassSpringDamper";
  spec.guid = "{0}";
  spec.seed = 18446744073709551615ull;
  spec.parameters = {{"k", VariableType::real, 0.1 + 0.2, 0, ""},
                     {"n", VariableType::integer, 0, -9007199254740993ll, ""},
                     {"on", VariableType::boolean, 0, 1, ""},
                     {"file", VariableType::string, 0, 0, "table \"1\".csv"}};
  const fmi_export::ComponentSpec back = fmi_export::parse_spec(fmi_export::spec_json(spec), "x.json");
  EXPECT_EQ(back.type, spec.type);
  EXPECT_EQ(back.guid, spec.guid);
  EXPECT_EQ(back.seed, spec.seed);
  ASSERT_EQ(back.parameters.size(), 4u);
  EXPECT_EQ(back.parameters[0].real, 0.1 + 0.2);
  EXPECT_EQ(back.parameters[1].integer, -9007199254740993ll);
  EXPECT_EQ(back.parameters[2].type, VariableType::boolean);
  EXPECT_EQ(back.parameters[2].integer, 1);
  EXPECT_EQ(back.parameters[3].text, "table \"1\".csv");
}

TEST(FmiExportSpec, MalformedTextNamesTheFile) {
  try {
    fmi_export::parse_spec("{\"type\": 1}", "resources/marops_component.json");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.category(), ErrorCategory::config);
    EXPECT_NE(std::string(e.what()).find("resources/marops_component.json: "), std::string::npos) << e.what();
  }
}

TEST(FmiExportSpec, InstanceSeedsDifferByName) {
  EXPECT_EQ(fmi_export::instance_seed(7, "m"), fmi_export::instance_seed(7, "m"));
  EXPECT_NE(fmi_export::instance_seed(7, "m"), fmi_export::instance_seed(7, "n"));
  EXPECT_NE(fmi_export::instance_seed(7, "m"), fmi_export::instance_seed(8, "m"));
}

}  // namespace
