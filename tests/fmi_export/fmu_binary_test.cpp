// The FMU binary called directly through its C functions (dlopen), as a third-party master calls it: a wrong guid is
// refused at instantiation with a logged message; a call out of order or a bad value reference returns fmi2Error with
// the component's message logged (no exception crosses the C boundary); serialized state restores the outputs; reset
// starts over.
#include <dlfcn.h>
#include <gtest/gtest.h>

#include <cstdarg>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "../common/temp_dir_test.hpp"
#include "fmi2_api.hpp"
#include "marops/fmi_export/export_plan.hpp"
#include "marops/models/register.hpp"

namespace {

namespace fs = std::filesystem;
namespace v2 = marops::fmi::v2;
// fmi2GetReal and fmi2SetReal as the standard declares them (the importer reaches them through scalar_component.hpp).
using GetRealFn = int (*)(v2::Instance, const v2::ValueRef refs[], std::size_t n, double values[]);
using SetRealFn = int (*)(v2::Instance, const v2::ValueRef refs[], std::size_t n, const double values[]);
using namespace marops;

std::vector<std::string> logged;

void logger(v2::Environment, v2::String, int, v2::String, v2::String message, ...) {
  va_list args;
  va_start(args, message);
  char text[2048];
  std::vsnprintf(text, sizeof text, message, args);
  va_end(args);
  logged.emplace_back(text);
}

class FmuBinary : public test_support::TempDirTest {
 protected:
  FmuBinary() : TempDirTest("fmu_binary") {}
  void SetUp() override {
    TempDirTest::SetUp();
    logged.clear();
    library_ = dlopen(MAROPS_FMU_MODULE, RTLD_NOW | RTLD_LOCAL);
    ASSERT_NE(library_, nullptr) << dlerror();
    const auto component = models::builtin_registry().create("MassSpringDamper");
    const fmi_export::ExportPlan plan = fmi_export::plan_export(*component, {});
    guid_ = plan.spec.guid;
    fs::create_directories(dir_ / "resources");
    std::ofstream(dir_ / "resources" / "marops_component.json") << fmi_export::spec_json(plan.spec);
  }
  void TearDown() override {
    if (library_) dlclose(library_);
    TempDirTest::TearDown();
  }
  template <class Fn>
  Fn fn(const char* name) {
    void* f = dlsym(library_, name);
    EXPECT_NE(f, nullptr) << name;
    return reinterpret_cast<Fn>(f);
  }
  v2::Instance instantiate(const std::string& guid) {
    return fn<v2::InstantiateFn>("fmi2Instantiate")("msd", v2::co_simulation, guid.c_str(),
                                                     ("file://" + (dir_ / "resources").string()).c_str(), &callbacks_,
                                                     0, 0);
  }
  void start(v2::Instance c) {
    ASSERT_EQ(fn<v2::SetupExperimentFn>("fmi2SetupExperiment")(c, 0, 0.0, 0.0, 0, 0.0), v2::ok);
    ASSERT_EQ(fn<v2::InstanceFn>("fmi2EnterInitializationMode")(c), v2::ok);
    const v2::ValueRef x0 = 3;  // the fourth real: x0
    const double half = 0.5;
    ASSERT_EQ(fn<SetRealFn>("fmi2SetReal")(c, &x0, 1, &half), v2::ok);
    ASSERT_EQ(fn<v2::InstanceFn>("fmi2ExitInitializationMode")(c), v2::ok);
  }
  double x(v2::Instance c) {
    const v2::ValueRef ref = 6;  // x
    double value = 0;
    EXPECT_EQ(fn<GetRealFn>("fmi2GetReal")(c, &ref, 1, &value), v2::ok);
    return value;
  }

  void* library_ = nullptr;
  std::string guid_;
  v2::Callbacks callbacks_{&logger, nullptr, nullptr, nullptr, nullptr};
};

TEST_F(FmuBinary, VersionAndPlatform) {
  EXPECT_STREQ(fn<const char* (*)()>("fmi2GetVersion")(), "2.0");
  EXPECT_STREQ(fn<const char* (*)()>("fmi2GetTypesPlatform")(), "default");
}

TEST_F(FmuBinary, AnotherGuidIsRefused) {
  EXPECT_EQ(instantiate("{not-this-one}"), nullptr);
  ASSERT_EQ(logged.size(), 1u);
  EXPECT_NE(logged[0].find("fmi2Instantiate: the guid {not-this-one} is not this FMU's"), std::string::npos)
      << logged[0];
}

TEST_F(FmuBinary, ErrorsAreReturnedAndLogged) {
  v2::Instance c = instantiate(guid_);
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(fn<v2::DoStepFn>("fmi2DoStep")(c, 0.0, 0.01, 1), v2::error);  // before initialization
  ASSERT_FALSE(logged.empty());
  EXPECT_NE(logged.back().find("fmi2DoStep: "), std::string::npos) << logged.back();
  start(c);
  const v2::ValueRef unknown = 99;
  double value = 0;
  EXPECT_EQ(fn<GetRealFn>("fmi2GetReal")(c, &unknown, 1, &value), v2::error);
  EXPECT_NE(logged.back().find("value reference 99"), std::string::npos) << logged.back();
  EXPECT_EQ(fn<v2::DoStepFn>("fmi2DoStep")(c, 0.0, 0.01, 1), v2::ok);
  fn<v2::FreeInstanceFn>("fmi2FreeInstance")(c);
}

TEST_F(FmuBinary, SerializedStateRestoresAndResetStartsOver) {
  v2::Instance c = instantiate(guid_);
  ASSERT_NE(c, nullptr);
  start(c);
  const auto step = fn<v2::DoStepFn>("fmi2DoStep");
  for (int k = 0; k < 10; ++k) ASSERT_EQ(step(c, k * 0.01, 0.01, 1), v2::ok);
  const double at_10 = x(c);
  v2::State state = nullptr;
  ASSERT_EQ(fn<v2::GetStateFn>("fmi2GetFMUstate")(c, &state), v2::ok);
  std::size_t size = 0;
  ASSERT_EQ(fn<v2::StateSizeFn>("fmi2SerializedFMUstateSize")(c, state, &size), v2::ok);
  std::vector<char> bytes(size);
  ASSERT_EQ(fn<v2::SerializeFn>("fmi2SerializeFMUstate")(c, state, bytes.data(), size), v2::ok);
  ASSERT_EQ(fn<v2::FreeStateFn>("fmi2FreeFMUstate")(c, &state), v2::ok);
  for (int k = 10; k < 20; ++k) ASSERT_EQ(step(c, k * 0.01, 0.01, 1), v2::ok);
  EXPECT_NE(x(c), at_10);
  v2::State back = nullptr;
  ASSERT_EQ(fn<v2::DeserializeFn>("fmi2DeSerializeFMUstate")(c, bytes.data(), size, &back), v2::ok);
  ASSERT_EQ(fn<v2::SetStateFn>("fmi2SetFMUstate")(c, back), v2::ok);
  EXPECT_EQ(x(c), at_10);
  ASSERT_EQ(fn<v2::FreeStateFn>("fmi2FreeFMUstate")(c, &back), v2::ok);
  ASSERT_EQ(fn<v2::InstanceFn>("fmi2Reset")(c), v2::ok);
  start(c);
  EXPECT_EQ(x(c), 0.5);
  EXPECT_EQ(fn<v2::InstanceFn>("fmi2Terminate")(c), v2::ok);
  fn<v2::FreeInstanceFn>("fmi2FreeInstance")(c);
}

}  // namespace
