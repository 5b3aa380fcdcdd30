#include "marops/core/observer.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "marops/core/error.hpp"
#include "marops/core/execution.hpp"
#include "test_components.hpp"

namespace marops {

namespace {
std::unique_ptr<Execution> clock_and_gain() {
  auto s = std::make_unique<System>();
  auto clock = std::make_unique<testing::Clock>();
  clock->setup(testing::context_for("clock"));
  s->add_component("clock", std::move(clock));
  auto gain = std::make_unique<testing::Gain>();
  gain->setup(testing::context_for("gain"));
  s->add_component("gain", std::move(gain));
  s->connect({"clock.t", "gain.u", 10.0, 0, ""});
  return std::make_unique<Execution>(std::move(s), from_seconds(0.25));
}

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
}  // namespace

TEST(CsvRecorder, WritesHeaderRowsAndDecimation) {
  const std::string path = (std::filesystem::temp_directory_path() / "marops_recorder_test.csv").string();
  auto e = clock_and_gain();
  auto recorder = std::make_shared<CsvRecorder>(path, std::vector<std::string>{"clock.t", "gain.*"}, 2);
  e->add_observer(recorder);
  e->initialize();
  for (int k = 0; k < 4; ++k) e->step();
  e->terminate();
  // Columns: clock.t, then gain.* in declaration order (gain, u, y, steps, flag, count_in; the string is NaN).
  const std::string expected =
      "time,clock.t,gain.gain,gain.u,gain.y,gain.steps,gain.flag,gain.count_in,gain.label\n"
      "0,0,1,0,0,0,0,0,nan\n"
      "0.5,0.5,1,5,2.5,2,0,0,nan\n"
      "1,1,1,10,7.5,4,0,0,nan\n";
  EXPECT_EQ(read_file(path), expected);
  EXPECT_EQ(recorder->rows_written(), 3);
}

TEST(CsvRecorder, PatternMatchingNothingIsAnError) {
  auto e = clock_and_gain();
  auto recorder = std::make_shared<CsvRecorder>("/tmp/unused.csv", std::vector<std::string>{"crane.*"});
  e->add_observer(recorder);
  try {
    e->initialize();
    FAIL();
  } catch (const Error& err) {
    EXPECT_EQ(std::string(err.what()).rfind("pattern 'crane.*' matches no variable", 0), 0u) << err.what();
  }
}

TEST(LastValueObserver, KeepsLatestValues) {
  auto e = clock_and_gain();
  auto last = std::make_shared<LastValueObserver>(std::vector<std::string>{"clock.t", "gain.y"});
  e->add_observer(last);
  e->initialize();
  for (int k = 0; k < 3; ++k) e->step();
  const auto snap = last->snapshot();
  EXPECT_EQ(snap.step, 3);
  EXPECT_EQ(snap.time, from_seconds(0.75));
  ASSERT_EQ(snap.values.size(), 2u);
  EXPECT_DOUBLE_EQ(snap.values[0], 0.75);
  EXPECT_DOUBLE_EQ(last->value("gain.y"), 5.0);
  EXPECT_THROW(last->value("gain.u"), Error);
}

}  // namespace marops
