#include "marops/core/system.hpp"

#include <gtest/gtest.h>

#include "../common/error_message.hpp"
#include "marops/core/error.hpp"
#include "test_components.hpp"

namespace marops {

namespace {
std::unique_ptr<System> two_gains() {
  auto s = std::make_unique<System>();
  s->add_component("first", std::make_unique<testing::Gain>());
  s->add_component("second", std::make_unique<testing::Gain>());
  return s;
}

std::string build_error(System& s) { return test_support::error_message([&] { s.build(); }, ErrorCategory::config); }
}  // namespace

TEST(Glob, MatchesStarsAndQuestionMarks) {
  EXPECT_TRUE(glob_match("crane.*", "crane.tipPosition[1]"));
  EXPECT_TRUE(glob_match("*.x", "msd.x"));
  EXPECT_TRUE(glob_match("a?c", "abc"));
  EXPECT_FALSE(glob_match("a?c", "abbc"));
  EXPECT_TRUE(glob_match("*Position[?]", "crane.tipPosition[3]"));
  EXPECT_FALSE(glob_match("crane.*", "vessel.x"));
}

TEST(System, UnknownInstanceListsCloseNames) {
  auto s = two_gains();
  s->connect({"frist.y", "second.u", 1, 0, "test.json: /connections/0"});
  EXPECT_EQ(build_error(*s),
            "test.json: /connections/0: connection from 'frist.y': unknown instance 'frist' (did you mean: first?)");
}

TEST(System, UnknownVariableListsCloseNames) {
  auto s = two_gains();
  s->connect({"first.yy", "second.u", 1, 0, ""});
  EXPECT_EQ(build_error(*s),
            "connection from 'first.yy': unknown variable 'yy' in instance 'first' (Gain) (did you mean: y, u?)");
}

TEST(System, CausalityMismatch) {
  auto s = two_gains();
  s->connect({"first.u", "second.u", 1, 0, ""});
  EXPECT_EQ(build_error(*s), "connection source 'first.u' is input, expected an output");
  auto t = two_gains();
  t->connect({"first.y", "second.y", 1, 0, ""});
  EXPECT_EQ(build_error(*t), "connection target 'second.y' is output, expected an input");
}

TEST(System, TypeMismatch) {
  auto s = two_gains();
  s->connect({"first.steps", "second.u", 1, 0, ""});
  EXPECT_EQ(build_error(*s), "type mismatch: 'first.steps' is integer but 'second.u' is real");
}

TEST(System, InputDrivenTwice) {
  auto s = two_gains();
  s->connect({"first.y", "second.u", 1, 0, ""});
  s->connect({"second.y", "second.u", 1, 0, ""});
  EXPECT_EQ(build_error(*s), "input 'second.u' is driven twice: by 'first.y' and by 'second.y'");
}

TEST(System, ReportsEveryProblemAtOnce) {
  auto s = two_gains();
  s->connect({"first.q", "second.u", 1, 0, ""});
  s->connect({"first.y", "second.z", 1, 0, ""});
  const std::string m = build_error(*s);
  EXPECT_EQ(m.rfind("2 problems in the system:", 0), 0u) << m;
}

TEST(System, AlgebraicLoopPrintsTheCycle) {
  auto s = std::make_unique<System>();
  s->add_component("a", std::make_unique<testing::Clock>(true));
  s->add_component("b", std::make_unique<testing::Clock>(true));
  s->connect({"a.y", "b.u", 1, 0, ""});
  s->connect({"b.y", "a.u", 1, 0, ""});
  EXPECT_EQ(build_error(*s), "algebraic loop among direct-feedthrough variables: a.u -> a.y -> b.u -> b.y -> a.u");
}

TEST(System, LoopWithoutFeedthroughIsFine) {
  auto s = std::make_unique<System>();
  s->add_component("a", std::make_unique<testing::Clock>(false));
  s->add_component("b", std::make_unique<testing::Clock>(true));
  s->connect({"a.y", "b.u", 1, 0, ""});
  s->connect({"b.y", "a.u", 1, 0, ""});
  EXPECT_NO_THROW(s->build());
}

TEST(System, DuplicateAndBadInstanceNames) {
  System s;
  s.add_component("a", std::make_unique<testing::Gain>());
  EXPECT_THROW(s.add_component("a", std::make_unique<testing::Gain>()), Error);
  EXPECT_THROW(s.add_component("a.b", std::make_unique<testing::Gain>()), Error);
  EXPECT_THROW(s.add_component("c", std::make_unique<testing::Gain>(), 0), Error);
}

TEST(System, VectorConnectionExpandsArrays) {
  class Arrays : public NativeComponent {
   public:
    Arrays() : NativeComponent("Arrays") {
      real_array("out", out, 3, Causality::output, "m", "outputs");
      real_array("in", in, 3, Causality::input, "m", "inputs");
    }
    double out[3] = {1, 2, 3}, in[3] = {0, 0, 0};

   protected:
    void on_step(time_ns, time_ns) override {}
  };
  System s;
  s.add_component("p", std::make_unique<Arrays>());
  s.add_component("q", std::make_unique<Arrays>());
  s.connect_vector("p.out", "q.in");
  s.build();
  ASSERT_EQ(s.connections().size(), 3u);
  EXPECT_EQ(s.connections()[2].from, "p.out[3]");
  EXPECT_EQ(s.connections()[2].to, "q.in[3]");
  EXPECT_EQ(s.match("q.in*").size(), 3u);
}

}  // namespace marops
