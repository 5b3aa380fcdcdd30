#include "marops/core/native_component.hpp"

#include <gtest/gtest.h>

#include "marops/core/error.hpp"
#include "marops/models/reference/mass_spring_damper.hpp"
#include "test_components.hpp"

namespace marops {

using testing::Gain;

TEST(NativeComponent, DescribesBoundVariables) {
  Gain g;
  const auto& d = g.description();
  EXPECT_EQ(d.type_name, "Gain");
  const auto* u = d.find("u");
  ASSERT_NE(u, nullptr);
  EXPECT_EQ(u->causality, Causality::input);
  EXPECT_EQ(u->type, VariableType::real);
  EXPECT_EQ(d.find("steps")->type, VariableType::integer);
  EXPECT_EQ(d.find("flag")->type, VariableType::boolean);
  EXPECT_EQ(d.find("label")->type, VariableType::string);
  EXPECT_EQ(d.find("gain")->variability, Variability::fixed);
}

TEST(NativeComponent, BatchedGetSetByValueReference) {
  Gain g;
  const value_ref refs[] = {g.description().find("gain")->reference, g.description().find("u")->reference};
  const double in[] = {3.0, 2.0};
  g.set_real(refs, 2, in);
  double out[2] = {0, 0};
  g.get_real(refs, 2, out);
  EXPECT_EQ(out[0], 3.0);
  EXPECT_EQ(out[1], 2.0);
  const value_ref bad = 999;
  EXPECT_THROW(g.get_real(&bad, 1, out), Error);
}

namespace {
// A vector with named elements: one unit each, one unit for all, refinements on every element, a bad unit list.
class Planar : public NativeComponent {
 public:
  explicit Planar(bool bad_units = false) : NativeComponent("Planar") {
    real_vector({"pos.north", "pos.east", "pos.yaw"}, position, Causality::input, {"m", "m", "rad"}, "position");
    real_vector({"limit.x", "limit.y"}, limit, Causality::parameter, {"N"}, "limits").range(0.0, 5.0);
    real_vector({"cmd.x", "cmd.y"}, cmd, Causality::output, {"N"}, "command").depends_on({"pos.north"});
    if (bad_units) real_vector({"bad.a", "bad.b", "bad.c"}, position, Causality::input, {"m", "m"}, "bad");
  }
  double position[3] = {1.0, 2.0, 3.0};
  double limit[2] = {4.0, 5.0};
  double cmd[2] = {0.0, 0.0};

 protected:
  void on_step(time_ns, time_ns) override {}
};
}  // namespace

TEST(NativeComponent, RealVectorBindsNamedElements) {
  Planar p;
  const auto& d = p.description();
  ASSERT_NE(d.find("pos.yaw"), nullptr);
  EXPECT_EQ(d.find("pos.east")->unit, "m");
  EXPECT_EQ(d.find("pos.yaw")->unit, "rad");
  EXPECT_EQ(d.find("pos.yaw")->start_real, 3.0);
  EXPECT_EQ(d.find("pos.north")->description, "position");
  EXPECT_EQ(d.find("limit.y")->unit, "N");
  for (const char* name : {"limit.x", "limit.y"}) {
    ASSERT_TRUE(d.find(name)->min.has_value());
    EXPECT_EQ(*d.find(name)->min, 0.0);
    EXPECT_EQ(*d.find(name)->max, 5.0);
  }
  EXPECT_FALSE(d.find("pos.north")->min.has_value());
  for (const char* name : {"cmd.x", "cmd.y"}) {
    EXPECT_EQ(d.find(name)->direct_dependencies, std::vector<std::string>{"pos.north"});
  }
  const value_ref ref = d.find("pos.east")->reference;
  const double v = 7.0;
  p.set_real(&ref, 1, &v);
  EXPECT_EQ(p.position[1], 7.0);
  EXPECT_THROW(Planar(true), Error);
}

namespace {
// Parameters declared in one row with their defaults: a real, an integer, a boolean, a vector and an array; the
// members have no initializer of their own. bad_defaults gives a vector one default too few.
class Rows : public NativeComponent {
 public:
  explicit Rows(bool bad_defaults = false) : NativeComponent("Rows") {
    parameter("mass", &mass, 2.5, "kg", "mass").min(0.0);
    parameter("mode", &mode, 3, "mode").range(0, 5);
    parameter("on", &on, true, "switch");
    parameter_vector({"k.x", "k.y"}, k, {10.0, 20.0}, {"N/m"}, "stiffness");
    parameter_array("w", w, {0.5, 1.5, 2.5}, "", "weights", 0.0, 3.0);
    if (bad_defaults) parameter_vector({"bad.a", "bad.b"}, k, {1.0}, {"m"}, "bad");
  }
  double mass;
  std::int64_t mode;
  bool on;
  double k[2];
  double w[3];

 protected:
  void on_step(time_ns, time_ns) override {}
};
}  // namespace

TEST(NativeComponent, ParameterRowsSetTheMemberAndDescribeIt) {
  Rows r;
  EXPECT_EQ(r.mass, 2.5);
  EXPECT_EQ(r.mode, 3);
  EXPECT_TRUE(r.on);
  EXPECT_EQ(r.k[1], 20.0);
  EXPECT_EQ(r.w[2], 2.5);
  const auto& d = r.description();
  const auto* mass = d.find("mass");
  ASSERT_NE(mass, nullptr);
  EXPECT_EQ(mass->causality, Causality::parameter);
  EXPECT_EQ(mass->variability, Variability::fixed);
  EXPECT_EQ(mass->unit, "kg");
  EXPECT_EQ(mass->start_real, 2.5);
  EXPECT_EQ(*mass->min, 0.0);
  EXPECT_EQ(d.find("mode")->type, VariableType::integer);
  EXPECT_EQ(d.find("mode")->start_real, 3.0);
  EXPECT_EQ(*d.find("mode")->max, 5.0);
  EXPECT_EQ(d.find("on")->type, VariableType::boolean);
  EXPECT_EQ(d.find("on")->start_real, 1.0);
  EXPECT_EQ(d.find("k.x")->start_real, 10.0);
  EXPECT_EQ(d.find("k.y")->unit, "N/m");
  EXPECT_EQ(d.find("w[1]")->start_real, 0.5);
  EXPECT_EQ(*d.find("w[3]")->max, 3.0);
  EXPECT_EQ(d.find("w[2]")->causality, Causality::parameter);
  EXPECT_THROW(Rows(true), Error);
}

TEST(NativeComponent, EnforcesLifecycleOrder) {
  Gain g;
  EXPECT_THROW(g.initialize(), Error);  // before setup
  EXPECT_THROW(g.do_step(0, 1), Error);
  g.setup(testing::context_for("g"));
  EXPECT_THROW(g.setup(testing::context_for("g")), Error);
  g.initialize();
  g.do_step(0, 1000);
  EXPECT_EQ(g.steps, 1);
  g.terminate();
  EXPECT_THROW(g.do_step(1000, 1000), Error);
  EXPECT_EQ(g.lifecycle_state(), LifecycleState::terminated);
}

TEST(NativeComponent, RejectsBadParametersNamingThem) {
  models::MassSpringDamper m;
  m.setup(testing::context_for("spring"));
  const value_ref mass = m.description().find("m")->reference;
  const double negative = -1.0;
  m.set_real(&mass, 1, &negative);
  try {
    m.initialize();
    FAIL() << "negative mass accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.category(), ErrorCategory::config);
    EXPECT_STREQ(e.what(), "spring (MassSpringDamper): parameter 'm' must be >= 1e-12 kg, got -1");
  }
  models::MassSpringDamper n;
  n.setup(testing::context_for("spring"));
  const double nan = std::nan("");
  const value_ref k = n.description().find("k")->reference;
  n.set_real(&k, 1, &nan);
  try {
    n.initialize();
    FAIL() << "NaN stiffness accepted";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "spring (MassSpringDamper): parameter 'k' must be finite, got nan");
  }
}

TEST(NativeComponent, SaveAndRestoreState) {
  Gain g;
  g.setup(testing::context_for("g"));
  g.initialize();
  g.u = 2.0;
  g.do_step(0, 10);
  const ComponentState saved = g.save_state();
  g.u = 5.0;
  g.do_step(10, 10);
  EXPECT_EQ(g.y, 5.0);
  g.restore_state(saved);
  EXPECT_EQ(g.y, 2.0);
  EXPECT_EQ(g.u, 2.0);
  EXPECT_EQ(g.steps, 1);
}

}  // namespace marops
