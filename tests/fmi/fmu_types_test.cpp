// Feedthrough passes every variable type through (FMI 3: Float32/64, Int8-64, UInt8-64, Boolean, String, Binary,
// Enumeration; FMI 2: Real, Integer, Boolean, String, Enumeration), and the model description maps onto the core's.
#include <cmath>
#include <cstdint>
#include <limits>

#include "fmu_test_support.hpp"
#include "marops/core/error.hpp"

using fmu_test::Fmu;
using fmu_test::reference_fmu;
using marops::Causality;
using marops::VariableType;
using marops::Variability;

namespace {
constexpr marops::time_ns step = 10000000;  // 0.01 s
}

TEST(FeedthroughFmu3, EveryTypePassesThrough) {
  const std::string path = reference_fmu(3, "Feedthrough");
  FMU_OR_SKIP(path);
  Fmu fmu(path, 1.0);
  fmu.initialize();
  fmu.set("Float32_continuous_input", 0.1);
  fmu.set("Float64_continuous_input", 1.0 / 3.0);
  fmu.set("Float64_discrete_input", -2.5);
  const std::int64_t big = std::numeric_limits<std::int64_t>::max();
  const std::vector<std::pair<std::string, std::int64_t>> integers = {
      {"Int8", -128},       {"UInt8", 255},           {"Int16", -32768},   {"UInt16", 65535},
      {"Int32", -2147483647 - 1}, {"UInt32", 4294967295LL}, {"Int64", -big - 1}, {"UInt64", big}};
  for (const auto& [type, value] : integers) fmu.set_integer(type + "_input", value);
  fmu.set_boolean("Boolean_input", true);
  fmu.set_text("String_input", "marops");
  fmu.set_text("Binary_input", "00ff10");
  fmu.set_integer("Enumeration_input", 2);
  fmu.step(step);
  EXPECT_EQ(fmu.real("Float32_continuous_output"), static_cast<double>(0.1f));  // rounded to float once
  EXPECT_EQ(fmu.real("Float64_continuous_output"), 1.0 / 3.0);
  EXPECT_EQ(fmu.real("Float64_discrete_output"), -2.5);
  for (const auto& [type, value] : integers) EXPECT_EQ(fmu.integer(type + "_output"), value) << type;
  EXPECT_TRUE(fmu.boolean("Boolean_output"));
  EXPECT_EQ(fmu.text("String_output"), "marops");
  EXPECT_EQ(fmu.text("Binary_output"), "00ff10");
  EXPECT_EQ(fmu.integer("Enumeration_output"), 2);
  // Values outside the FMU's type are refused, naming the type, before they reach the FMU.
  EXPECT_THROW(fmu.set_integer("Int8_input", 128), marops::Error);
  EXPECT_THROW(fmu.set_integer("UInt16_input", -1), marops::Error);
  EXPECT_THROW(fmu.set_text("Binary_input", "abc"), marops::Error);
}

TEST(FeedthroughFmu3, DescriptionMapsOntoTheCoreModel) {
  const std::string path = reference_fmu(3, "Feedthrough");
  FMU_OR_SKIP(path);
  Fmu fmu(path);
  const auto& d = fmu.component().description();
  EXPECT_EQ(d.type_name, "Feedthrough");
  EXPECT_EQ(d.find("time"), nullptr);  // the independent variable is the master's time, not a variable
  EXPECT_EQ(fmu.var("Float32_continuous_input").type, VariableType::real);
  EXPECT_EQ(fmu.var("UInt64_output").type, VariableType::integer);
  EXPECT_EQ(fmu.var("Binary_input").type, VariableType::string);
  EXPECT_EQ(fmu.var("Binary_input").start_string, "666f6f");
  EXPECT_EQ(fmu.var("String_input").start_string, "Set me!");
  EXPECT_EQ(fmu.var("Float64_fixed_parameter").causality, Causality::parameter);
  EXPECT_EQ(fmu.var("Float64_fixed_parameter").variability, Variability::fixed);
  EXPECT_EQ(fmu.var("Float64_tunable_parameter").variability, Variability::tunable);
  EXPECT_EQ(fmu.var("Float64_discrete_input").variability, Variability::discrete);
  const auto& e = fmu.var("Enumeration_input");
  ASSERT_EQ(e.choices.size(), 2u);
  EXPECT_EQ(e.choices[1].name, "Option 2");
  EXPECT_EQ(e.choices[1].value, 2);
  // ModelStructure: each output depends without delay on its input only.
  EXPECT_EQ(fmu.var("Int8_output").direct_dependencies, std::vector<std::string>{"Int8_input"});
}

TEST(BouncingBallFmu3, UnitsAndRangesComeFromTheDeclaredType) {
  const std::string path = reference_fmu(3, "BouncingBall");
  FMU_OR_SKIP(path);
  Fmu fmu(path);
  EXPECT_EQ(fmu.var("h").unit, "m");
  EXPECT_EQ(fmu.var("v").unit, "m/s");
  EXPECT_EQ(fmu.var("h").description, "Position of the ball");
  EXPECT_EQ(fmu.var("h").start_real, 1.0);
}

TEST(StateSpaceFmu3, ArraysAreNamedElementByElement) {
  const std::string path = reference_fmu(3, "StateSpace");
  FMU_OR_SKIP(path);
  Fmu fmu(path, 1.0);
  const auto& d = fmu.component().description();
  // The sizes m = n = r = 3 are structural parameters: the arrays are sized by their start values, which stay fixed.
  EXPECT_EQ(fmu.var("n").causality, Causality::local);
  ASSERT_NE(d.find("A[9]"), nullptr);  // a 3 x 3 matrix, row by row
  EXPECT_EQ(d.find("A[10]"), nullptr);
  EXPECT_EQ(fmu.var("u[3]").start_real, 3.0);
  EXPECT_EQ(fmu.var("u[2]").causality, Causality::input);
  fmu.set("u[1]", 4.0);  // before initialization, in initialization mode, as a scenario's start values are
  fmu.initialize();
  // y = C x + D u with C = D = I and x(0) = 0: y = u = (4, 2, 3); then one element of u set alone.
  EXPECT_EQ(fmu.real("y[1]"), 4.0);
  EXPECT_EQ(fmu.real("y[2]"), 2.0);
  EXPECT_EQ(fmu.real("y[3]"), 3.0);
  fmu.set("u[2]", 5.0);
  EXPECT_EQ(fmu.real("u[1]"), 4.0);
  EXPECT_EQ(fmu.real("u[2]"), 5.0);
  EXPECT_EQ(fmu.real("u[3]"), 3.0);
  fmu.step(step);
  EXPECT_GT(fmu.real("y[2]"), 5.0);  // x grows with x' = A x + B u = x + u > 0
}

TEST(FeedthroughFmu2, EveryTypePassesThrough) {
  const std::string path = reference_fmu(2, "Feedthrough");
  FMU_OR_SKIP(path);
  Fmu fmu(path, 1.0);
  fmu.set("Float64_fixed_parameter", 4.25);  // before initialization, as a scenario's parameters are
  fmu.initialize();
  fmu.set("Float64_continuous_input", 1.0 / 3.0);
  fmu.set("Float64_discrete_input", -2.5);
  fmu.set_integer("Int32_input", -2147483647 - 1);
  fmu.set_boolean("Boolean_input", true);
  fmu.set_text("String_input", "marops");
  fmu.set_integer("Enumeration_input", 2);
  fmu.step(step);
  EXPECT_EQ(fmu.real("Float64_fixed_parameter"), 4.25);
  EXPECT_EQ(fmu.real("Float64_continuous_output"), 1.0 / 3.0);
  EXPECT_EQ(fmu.real("Float64_discrete_output"), -2.5);
  EXPECT_EQ(fmu.integer("Int32_output"), -2147483647 - 1);
  EXPECT_TRUE(fmu.boolean("Boolean_output"));
  EXPECT_EQ(fmu.text("String_output"), "marops");
  EXPECT_EQ(fmu.integer("Enumeration_output"), 2);
  EXPECT_THROW(fmu.set_integer("Int32_input", 2147483648LL), marops::Error);  // an fmi2Integer has 32 bits
}
