// The Modelica Association's Reference FMUs (FMI 2.0 and 3.0 Co-Simulation) imported and run: every model runs to its
// default stop time; Dahlquist against its closed form and against the result it carries; VanDerPol, BouncingBall
// and Stair against theirs; Resource reads its resource file; save/restore of the FMU state.
#include <cmath>

#include "fmu_test_support.hpp"
#include "marops/core/error.hpp"

using fmu_test::Fmu;
using fmu_test::reference_fmu;
using marops::time_ns;

namespace {

constexpr time_ns ms = 1000000;

// Steps the FMU with step h from 0 and compares every row of its reference result (rows at t = i h) with our values
// of the named columns. Returns the largest difference seen.
double compare_with_reference(int version, const std::string& model, time_ns h, const std::vector<std::string>& names,
                              double tolerance) {
  const std::string path = reference_fmu(version, model);
  Fmu fmu(path);  // extracts the FMU into the test's cache, where its reference result is read
  const auto ref = fmu_test::reference_result(path, model);
  fmu.initialize();
  double worst = 0;
  for (std::size_t i = 0; i < ref.rows.size(); ++i) {
    EXPECT_NEAR(ref.rows[i][0], marops::to_seconds(fmu.time()), 1e-12) << model << " row " << i;
    for (const auto& name : names) {
      const double expected = ref.rows[i][ref.column(name)];
      const auto& v = fmu.var(name);
      const double ours = v.type == marops::VariableType::real ? fmu.real(name) : static_cast<double>(fmu.integer(name));
      worst = std::max(worst, std::fabs(ours - expected));
      EXPECT_NEAR(ours, expected, tolerance) << model << " FMI " << version << " " << name << " at t = " << ref.rows[i][0];
    }
    if (i + 1 < ref.rows.size()) fmu.step(h);
  }
  return worst;
}

}  // namespace

class ReferenceFmus : public ::testing::TestWithParam<int> {};

TEST_P(ReferenceFmus, EveryCoSimulationModelRunsToItsStopTime) {
  const int version = GetParam();
  std::vector<std::string> models = {"BouncingBall", "Dahlquist", "Feedthrough", "Resource", "Stair", "VanDerPol"};
  if (version == 3) models.insert(models.end(), {"StateSpace"});
  for (const auto& model : models) {
    const std::string path = reference_fmu(version, model);
    FMU_OR_SKIP(path);
    Fmu fmu(path, 1.0);
    fmu.initialize();
    for (int i = 0; i < 100; ++i) fmu.step(10 * ms);
    fmu.component().terminate();
    EXPECT_EQ(fmu.component().lifecycle_state(), marops::LifecycleState::terminated) << model;
  }
}

TEST_P(ReferenceFmus, DahlquistFollowsItsForwardEulerSolutionOfTheClosedForm) {
  const int version = GetParam();
  const std::string path = reference_fmu(version, "Dahlquist");
  FMU_OR_SKIP(path);
  // x' = -k x, x(0) = 1. The FMU integrates with forward Euler of its own fixed step h = 0.1 s (fixedInternalStepSize),
  // so at t = n h it holds (1 - k h)^n = exp(-c t) with c = -ln(1 - k h) / h >= k: against the closed form exp(-k t) the
  // error is exp(-k t) (1 - exp(-(c - k) t)), the Euler error bound used as the tolerance (plus 1e-12 for rounding).
  const double k = 0.5, h = 0.1;
  Fmu fmu(path, 10.0);
  fmu.set("k", k);
  fmu.initialize();
  const double c = -std::log(1.0 - k * h) / h;
  for (int n = 0; n <= 100; ++n) {
    const double t = n * h;
    const double exact = std::exp(-k * t);
    const double euler_bound = exact * (1.0 - std::exp(-(c - k) * t));
    EXPECT_NEAR(fmu.real("x"), exact, euler_bound + 1e-12) << "t = " << t;
    EXPECT_NEAR(fmu.real("x"), std::pow(1.0 - k * h, n), 1e-12) << "t = " << t;  // the Euler recursion itself
    if (n < 100) fmu.step(100 * ms);
  }
}

// The reference results were written by the standard's own simulator from the same binaries with the FMU's default
// step, so our run differs only in how a communication point is rounded (t_ns * 1e-9 against the simulator's i * h);
// the FMUs step their fixed internal solver while time + step <= the communication point within 1e-6 s (their
// cosimulation.c), so such rounding does not change the solver steps taken and the results agree to the CSV's
// printed precision (17 significant digits): a tolerance of 1e-12 on values of order 1.
TEST_P(ReferenceFmus, DahlquistMatchesItsReferenceResult) {
  FMU_OR_SKIP(reference_fmu(GetParam(), "Dahlquist"));
  EXPECT_LT(compare_with_reference(GetParam(), "Dahlquist", 100 * ms, {"x"}, 1e-12), 1e-12);
}

TEST_P(ReferenceFmus, VanDerPolMatchesItsReferenceResult) {
  FMU_OR_SKIP(reference_fmu(GetParam(), "VanDerPol"));
  compare_with_reference(GetParam(), "VanDerPol", 10 * ms, {"x0", "x1"}, 1e-12);
}

TEST_P(ReferenceFmus, BouncingBallMatchesItsReferenceResult) {
  FMU_OR_SKIP(reference_fmu(GetParam(), "BouncingBall"));
  compare_with_reference(GetParam(), "BouncingBall", 10 * ms, {"h", "v"}, 1e-12);
}

// Stair counts up every second and asks to end the simulation when the counter reaches 10 (at t = 9 s): the run
// fails there naming the request, after matching every row before it.
TEST_P(ReferenceFmus, StairMatchesItsReferenceResultUntilItEnds) {
  const std::string path = reference_fmu(GetParam(), "Stair");
  FMU_OR_SKIP(path);
  Fmu fmu(path);
  const auto ref = fmu_test::reference_result(path, "Stair");
  fmu.initialize();
  for (std::size_t i = 0; i + 1 < ref.rows.size(); ++i) {
    EXPECT_EQ(static_cast<double>(fmu.integer("counter")), ref.rows[i][1]) << "t = " << ref.rows[i][0];
    if (i + 2 < ref.rows.size()) fmu.step(200 * ms);
  }
  try {
    fmu.step(200 * ms);
    FAIL() << "Stair did not end at 9 s";
  } catch (const marops::Error& e) {
    const std::string expected = GetParam() == 2 ? "fmi2DoStep at t = 8.8 s returned fmi2Discard"
                                                 : "fmi3DoStep from t = 8.8 s asked to terminate the simulation";
    EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
  }
}

TEST_P(ReferenceFmus, ResourceReadsItsResourceFile) {
  const std::string path = reference_fmu(GetParam(), "Resource");
  FMU_OR_SKIP(path);
  Fmu fmu(path, 1.0);
  fmu.initialize();
  fmu.step(10 * ms);
  // resources/y.txt begins with the letter 'a' (97), which the model outputs.
  EXPECT_EQ(fmu.integer("y"), 97);
}

TEST_P(ReferenceFmus, SavedStateRestoresTheTrajectory) {
  const std::string path = reference_fmu(GetParam(), "VanDerPol");
  FMU_OR_SKIP(path);
  Fmu fmu(path, 10.0);
  fmu.initialize();
  for (int i = 0; i < 50; ++i) fmu.step(10 * ms);
  const marops::ComponentState saved = fmu.component().save_state();
  ASSERT_NE(saved.find("fmu_state"), nullptr);
  EXPECT_EQ(saved.find("fmu_state")->kind, marops::StateKind::opaque);
  for (int i = 0; i < 30; ++i) fmu.step(10 * ms);
  const double x0 = fmu.real("x0"), x1 = fmu.real("x1");
  fmu.component().restore_state(saved);
  const time_ns restored_at = 50 * 10 * ms;
  for (int i = 0; i < 30; ++i) fmu.component().do_step(restored_at + i * 10 * ms, 10 * ms);
  EXPECT_EQ(fmu.real("x0"), x0);  // the same steps from the same state: bit-identical
  EXPECT_EQ(fmu.real("x1"), x1);
}

INSTANTIATE_TEST_SUITE_P(Fmi, ReferenceFmus, ::testing::Values(2, 3),
                         [](const ::testing::TestParamInfo<int>& p) { return "fmi" + std::to_string(p.param); });

// The Clocks FMU is a Scheduled Execution FMU (no CoSimulation element): refused, saying clocks are not supported
// (a Co-Simulation FMU with clocked variables is refused at the variable: fmu_validation_test.cpp).
TEST(ReferenceFmu3, ClocksAreRefusedWithAClearMessage) {
  const std::string path = reference_fmu(3, "Clocks");
  FMU_OR_SKIP(path);
  try {
    Fmu fmu(path);
    FAIL() << "the Clocks FMU was accepted";
  } catch (const marops::Error& e) {
    EXPECT_EQ(e.category(), marops::ErrorCategory::config);
    EXPECT_NE(std::string(e.what()).find("clocks, which are not supported"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("modelDescription.xml:2: no CoSimulation element"), std::string::npos) << e.what();
  }
}
