// `marops export-fmu`: a type with --set values, run back as "type": "fmu" by `marops run`, writes the same results.csv
// byte for byte as the native component; an instance of a scenario is exported; mistakes exit with 2.
#include <gtest/gtest.h>

#include <cstdlib>

#include "cli_support.hpp"

namespace {

using namespace marops::cli_test;

const char* scenario_of(const std::string& component) {
  static std::string text;
  text = R"({"name": "msd", "base_step_s": 0.01, "duration_s": 3, "components": [{"name": "msd", )" + component +
         R"(, "parameters": {"x0": 0.5}}], "recording": {"variables": ["msd.*"]}})";
  return text.c_str();
}

TEST(CliExportFmu, ExportedTypeRunsBackIdentically) {
  const auto dir = temp_dir("export_fmu");
  std::filesystem::create_directories(dir);
  setenv("XDG_CACHE_HOME", (dir / "cache").c_str(), 1);
  const Result exported = run("export-fmu MassSpringDamper --set k=2 --set c=0.1 --out msd.fmu", dir);
  ASSERT_EQ(exported.exit_code, 0) << exported.output;
  EXPECT_TRUE(contains(exported.output, "wrote msd.fmu: MassSpringDamper (9 variables, guid {")) << exported.output;
  std::ofstream(dir / "native.json") << scenario_of(R"("type": "MassSpringDamper")");
  std::ofstream(dir / "fmu.json") << scenario_of(R"("type": "fmu", "fmu": "msd.fmu")");
  // The FMU holds k and c; the native scenario gets them by --set.
  ASSERT_EQ(run("run native.json --set msd.k=2 --set msd.c=0.1 --out n --quiet", dir).exit_code, 0);
  const Result f = run("run fmu.json --out f --quiet", dir);
  ASSERT_EQ(f.exit_code, 0) << f.output;
  const std::string results = read_text(dir / "n" / "results.csv");
  EXPECT_GT(results.size(), 1000u);
  EXPECT_EQ(read_text(dir / "f" / "results.csv"), results);
  std::filesystem::remove_all(dir);
}

TEST(CliExportFmu, ScenarioInstanceIsExported) {
  const auto dir = temp_dir("export_fmu_scenario");
  std::filesystem::create_directories(dir);
  const Result r = run("export-fmu --scenario '" + source("scenarios/gunnerus_dp.json") +
                           "' --instance azimuth0_drive --out drive.fmu",
                       dir);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "ThrusterDrive")) << r.output;
  EXPECT_TRUE(std::filesystem::file_size(dir / "drive.fmu") > 100000);
  std::filesystem::remove_all(dir);
}

TEST(CliExportFmu, MistakesExitWithTwo) {
  const auto dir = temp_dir("export_fmu_errors");
  std::filesystem::create_directories(dir);
  const Result unknown = run("export-fmu MassSpringDamperr --out x.fmu", dir);
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_TRUE(contains(unknown.output, "did you mean")) << unknown.output;
  const Result no_instance = run("export-fmu --scenario '" + source("scenarios/gunnerus_dp.json") + "' --out x.fmu", dir);
  EXPECT_EQ(no_instance.exit_code, 2);
  EXPECT_TRUE(contains(no_instance.output, "--scenario and --instance go together")) << no_instance.output;
  const Result wrong_type = run("export-fmu MassSpringDamper --scenario '" + source("scenarios/gunnerus_dp.json") +
                                    "' --instance azimuth0_drive --out x.fmu",
                                dir);
  EXPECT_EQ(wrong_type.exit_code, 2);
  EXPECT_TRUE(contains(wrong_type.output, "is a ThrusterDrive, not a MassSpringDamper")) << wrong_type.output;
  const Result bad_set = run("export-fmu MassSpringDamper --set kk=1 --out x.fmu", dir);
  EXPECT_EQ(bad_set.exit_code, 2);
  EXPECT_TRUE(contains(bad_set.output, "did you mean: k")) << bad_set.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "x.fmu"));
  std::filesystem::remove_all(dir);
}

}  // namespace
