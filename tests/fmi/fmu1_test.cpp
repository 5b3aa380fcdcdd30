// FMI 1.0 Co-Simulation import, with the FMU Dahlquist1 this folder builds (test_fmus/fmi1_test_fmu.cpp): the
// description in the core's terms, the steps against the FMU's discrete solution and the closed form, the logger, an
// error status, the refused save/restore, and the same values and messages isolated in a host process.
#include "fmu1_decay.hpp"
#include "fmu_isolation_support.hpp"
#include "marops/core/error.hpp"

namespace {

using fmu_test::test_fmu;
using marops::Causality;
using marops::Variability;
using marops::VariableType;
constexpr marops::time_ns ms = 1000000;

constexpr double x0 = 2.0, k = -0.5;
constexpr fmu_test::Decay decay{x0, k, 0.01};

void set_up_decay(fmu_test::Fmu& fmu) {
  fmu.set("k", k);
  fmu.set("x0", x0);
  fmu.set_text("label", "tank");
}

}  // namespace

TEST(Fmu1, DescriptionInTheCoreTerms) {
  fmu_test::Fmu fmu(test_fmu("Dahlquist1"), 1.0, "decay");
  const marops::ModelDescription& d = fmu.component().description();
  EXPECT_EQ(d.type_name, "Dahlquist1");
  const auto& x = fmu.var("x");
  EXPECT_EQ(x.causality, Causality::output);
  EXPECT_EQ(x.variability, Variability::continuous);
  EXPECT_TRUE(x.direct_dependencies.empty());  // <DirectDependency/>: computed from the state alone
  EXPECT_EQ(fmu.var("state").causality, Causality::output);  // an alias of x
  const auto& minus_x = fmu.var("minus_x");  // a negated alias: listed, as its own variable
  EXPECT_EQ(minus_x.causality, Causality::output);
  EXPECT_EQ(minus_x.type, VariableType::real);
  EXPECT_EQ(minus_x.description, "-x");
  EXPECT_EQ(fmu.var("minus_steps").type, VariableType::integer);
  EXPECT_EQ(fmu.var("minus_k").causality, Causality::local);  // an alias's own start is not used: calculated
  EXPECT_EQ(fmu.var("minus_k").unit, "1/s");
  const auto& rate = fmu.var("k");                            // variability parameter, causality internal
  EXPECT_EQ(rate.causality, Causality::parameter);
  EXPECT_EQ(rate.variability, Variability::fixed);
  EXPECT_EQ(rate.unit, "1/s");  // from its declared type
  EXPECT_EQ(rate.min, -100.0);
  EXPECT_EQ(rate.max, 100.0);
  EXPECT_EQ(rate.start_real, -1.0);
  EXPECT_EQ(fmu.var("x0").causality, Causality::parameter);  // causality absent: internal
  const auto& scheme = fmu.var("scheme");
  EXPECT_EQ(scheme.type, VariableType::integer);
  ASSERT_EQ(scheme.choices.size(), 2u);  // FMI 1.0 items are numbered from 1
  EXPECT_EQ(scheme.choices[0].value, 1);
  EXPECT_EQ(scheme.choices[0].name, "euler");
  EXPECT_EQ(scheme.choices[1].value, 2);
  EXPECT_EQ(fmu.var("hold").causality, Causality::input);
  EXPECT_EQ(fmu.var("hold").type, VariableType::boolean);
  EXPECT_EQ(fmu.var("steps").variability, Variability::discrete);
  EXPECT_EQ(fmu.var("label").type, VariableType::string);
  EXPECT_EQ(fmu.var("label").start_string, "decay");
  EXPECT_EQ(fmu.var("summary").causality, Causality::output);
}

TEST(Fmu1, StepsAsTheFmusDiscreteSolutionAndWithinTheEulerBound) {
  fmu_test::Fmu fmu(test_fmu("Dahlquist1"), 1.0, "decay");
  set_up_decay(fmu);
  fmu.initialize();
  EXPECT_EQ(fmu.real("x"), x0);
  for (int n = 1; n <= 100; ++n) {
    fmu.step(10 * ms);
    const double x = fmu.real("x");
    EXPECT_NEAR(x, decay.discrete(n), decay.relative_tolerance * decay.discrete(n)) << "step " << n;
    EXPECT_NEAR(x, decay.closed_form(n), decay.euler_bound(n)) << "step " << n;
    EXPECT_EQ(fmu.real("state"), x);  // the alias reads the same value
    EXPECT_EQ(fmu.integer("steps"), n);
    EXPECT_EQ(fmu.boolean("odd"), n % 2 == 1);
  }
  EXPECT_EQ(fmu.text("summary"), "tank: 100 steps");
  EXPECT_GT(decay.closed_form(100) - fmu.real("x"), 0.0);  // Euler undershoots a decay: the bound is not slack by sign
}

// A negated alias reads minus its base's value and writes minus the value set, alone or in one call with its base
// (the same FMU value reference twice in one fmiGetReal), Real and Integer, in process and isolated.
TEST(Fmu1, NegatedAliasesReadAndWriteMinusTheirBase) {
  for (const auto isolation : {marops::fmi::Isolation::in_process, marops::fmi::Isolation::process}) {
    SCOPED_TRACE(isolation == marops::fmi::Isolation::process ? "isolated" : "in process");
    fmu_test::Fmu fmu(test_fmu("Dahlquist1"), 1.0, "decay", isolation);
    fmu.set("minus_k", -k);  // k = -(-k): the decay of set_up_decay
    fmu.set("x0", x0);
    fmu.set_integer("minus_fail_at_step", -1000);  // fail_at_step = 1000: never reached
    EXPECT_EQ(fmu.real("k"), k);
    EXPECT_EQ(fmu.real("minus_k"), -k);
    EXPECT_EQ(fmu.integer("fail_at_step"), 1000);
    EXPECT_EQ(fmu.integer("minus_fail_at_step"), -1000);
    fmu.initialize();
    const marops::Component& c = fmu.component();
    const marops::value_ref both[] = {fmu.var("x").reference, fmu.var("minus_x").reference};
    for (int n = 1; n <= 100; ++n) {
      fmu.step(10 * ms);
      const double x = fmu.real("x");
      EXPECT_NEAR(x, decay.discrete(n), decay.relative_tolerance * decay.discrete(n)) << "step " << n;
      EXPECT_EQ(fmu.real("minus_x"), -x) << "step " << n;  // exactly: a sign flip
      EXPECT_EQ(fmu.integer("minus_steps"), -n);
      double values[2] = {0.0, 0.0};
      c.get_real(both, 2, values);
      EXPECT_EQ(values[0], x);
      EXPECT_EQ(values[1], -x);
    }
  }
  EXPECT_TRUE(fmu_test::no_child_left());
}

TEST(Fmu1, BooleanInputAndEnumerationParameterHoldTheState) {
  for (const bool by_scheme : {false, true}) {
    fmu_test::Fmu fmu(test_fmu("Dahlquist1"), 1.0, "decay");
    set_up_decay(fmu);
    if (by_scheme) fmu.set_integer("scheme", 2);  // "frozen"
    else fmu.set_boolean("hold", true);
    fmu.initialize();
    for (int n = 0; n < 10; ++n) fmu.step(10 * ms);
    EXPECT_EQ(fmu.real("x"), x0);
    EXPECT_EQ(fmu.integer("steps"), 10);
  }
}

TEST(Fmu1, LoggerFormatsItsArgumentsIntoTheLogWithInstanceCategoryAndStatus) {
  auto records = std::make_shared<std::vector<marops::fmi::LogRecord>>();
  {
    marops::fmi::ImportOptions options;
    options.cache_directory = fmu_test::test_cache();
    options.log = [records](const marops::fmi::LogRecord& r) { records->push_back(r); };
    auto c = marops::fmi::import_fmu(test_fmu("Dahlquist1"), options);
    marops::SetupContext context;
    context.instance_name = "decay";
    c->setup(context);
    const std::string label = "tank";
    const std::int64_t length = 5000;
    c->set_string(&c->description().find("label")->reference, 1, &label);
    c->set_integer(&c->description().find("log_length")->reference, 1, &length);
    c->initialize();
    c->do_step(0, 10 * ms);
  }  // destroyed: the FMU logs as its instance is freed
  ASSERT_EQ(records->size(), 4u);
  // Logged inside fmiInstantiateSlave, before the instance was returned: found as the one being instantiated.
  EXPECT_EQ((*records)[0].message.rfind("instantiated from file:///", 0), 0u) << (*records)[0].message;
  for (const auto& r : *records) {
    EXPECT_EQ(r.instance, "decay");
    EXPECT_EQ(r.category, "info");
    EXPECT_EQ(r.status, "fmiOK");
  }
  EXPECT_EQ((*records)[1].message, "tank: x0 = 1, k = -1, from t = 0 s");
  // A message longer than the 2 KiB buffer is cut there (vsnprintf), not overrun.
  EXPECT_EQ((*records)[2].message, std::string(2047, '0'));
  EXPECT_EQ((*records)[3].message, "freed after 1 steps");
}

TEST(Fmu1, AnErrorStatusFailsTheStepNamingComponentTimeAndStatus) {
  fmu_test::Fmu fmu(test_fmu("Dahlquist1"), 1.0, "decay");
  fmu.set_integer("fail_at_step", 3);
  fmu.initialize();
  fmu.step(10 * ms);
  fmu.step(10 * ms);
  try {
    fmu.step(10 * ms);
    FAIL() << "step 3 did not fail";
  } catch (const marops::Error& e) {
    const std::string m = e.what();
    EXPECT_EQ(e.category(), marops::ErrorCategory::model);
    EXPECT_NE(m.find("decay (FMU Dahlquist1, " + test_fmu("Dahlquist1") + "): Dahlquist1_fmiDoStep at t = 0.02 s "
                     "returned fmiError (the FMU logged: step 3 fails (fail_at_step))"), std::string::npos) << m;
  }
  EXPECT_EQ(fmu.component().lifecycle_state(), marops::LifecycleState::failed);
  EXPECT_EQ(fmu.log().back().status, "fmiError");
  EXPECT_EQ(fmu.log().back().category, "error");
}

TEST(Fmu1, AnIntegerBeyond32BitsIsRefused) {
  fmu_test::Fmu fmu(test_fmu("Dahlquist1"), 1.0, "decay");
  try {
    fmu.set_integer("fail_at_step", std::int64_t{1} << 40);
    FAIL() << "accepted";
  } catch (const marops::Error& e) {
    EXPECT_NE(std::string(e.what()).find("Dahlquist1_fmiSetInteger: 1099511627776 does not fit the standard's Integer "
                                         "(32 bits)"), std::string::npos) << e.what();
  }
}

TEST(Fmu1, SaveAndRestoreAreRefusedInProcessAndIsolated) {
  for (const auto isolation : {marops::fmi::Isolation::in_process, marops::fmi::Isolation::process}) {
    fmu_test::Fmu fmu(test_fmu("Dahlquist1"), 1.0, "decay", isolation);
    fmu.initialize();
    fmu.step(10 * ms);
    try {
      (void)fmu.component().save_state();
      FAIL() << "save_state accepted";
    } catch (const marops::Error& e) {
      EXPECT_EQ(e.category(), marops::ErrorCategory::usage);
      EXPECT_NE(std::string(e.what()).find("decay (FMU Dahlquist1): the FMU cannot save its state (FMI 1.0 has no "
                                           "functions to get and set an FMU's state)"), std::string::npos) << e.what();
    }
    marops::ComponentState state;
    state.type_name = "Dahlquist1";
    EXPECT_THROW(fmu.component().restore_state(state), marops::Error);
  }
}

TEST(Fmu1, IsolatedInAHostProcessGivesTheSameValuesAndMessages) {
  fmu_test::Fmu local(test_fmu("Dahlquist1"), 1.0, "decay");
  {
    fmu_test::Fmu isolated(test_fmu("Dahlquist1"), 1.0, "decay", marops::fmi::Isolation::process);
    for (fmu_test::Fmu* f : {&local, &isolated}) {
      set_up_decay(*f);
      f->set_boolean("hold", false);
      f->initialize();
    }
    for (int n = 1; n <= 50; ++n) {
      local.step(10 * ms);
      isolated.step(10 * ms);
      EXPECT_EQ(isolated.real("x"), local.real("x")) << "step " << n;  // bit for bit
      EXPECT_EQ(isolated.integer("steps"), n);
      EXPECT_EQ(isolated.boolean("odd"), local.boolean("odd"));
    }
    EXPECT_EQ(isolated.text("summary"), "tank: 50 steps");
    ASSERT_GE(isolated.log().size(), 2u);
    EXPECT_EQ(isolated.log()[1].message, "tank: x0 = 2, k = -0.5, from t = 0 s");
    EXPECT_EQ(isolated.log()[1].status, "fmiOK");
  }
  EXPECT_TRUE(fmu_test::no_child_left());
}
