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

// A writer that counts what the Recorder hands it: any format sees the same rows and the same flush points.
class CountingWriter : public ResultWriter {
 public:
  struct Counts {
    std::size_t columns = 0, rows = 0;
    std::vector<std::size_t> flushed_at;  // rows written at each flush
    double last_value = -1;
  };
  explicit CountingWriter(Counts& counts) : counts_(counts) {}
  void open(const System&, const std::vector<std::string>& columns) override { counts_.columns = columns.size(); }
  void write_row(time_ns, const double* values) override {
    ++counts_.rows;
    counts_.last_value = values[0];
  }
  void flush() override { counts_.flushed_at.push_back(counts_.rows); }
  const std::string& path() const override { return path_; }

 private:
  Counts& counts_;
  std::string path_ = "(counting)";
};

TEST(Recorder, HandsRowsToItsWriterAndFlushesEvery1024RowsAndAtTheEnd) {
  auto e = clock_and_gain();
  CountingWriter::Counts counts;
  auto recorder = std::make_shared<Recorder>(std::make_unique<CountingWriter>(counts), std::vector<std::string>{"clock.t"});
  e->add_observer(recorder);
  e->initialize();
  for (int k = 0; k < 2500; ++k) e->step();
  e->terminate();
  EXPECT_EQ(counts.columns, 1u);
  EXPECT_EQ(counts.rows, 2501u);  // the initial row and one per step
  EXPECT_EQ(recorder->rows_written(), 2501);
  EXPECT_EQ(counts.flushed_at, (std::vector<std::size_t>{1024, 2048, 2501}));
  EXPECT_EQ(counts.last_value, 625.0);  // clock.t after 2500 steps of 0.25 s
  EXPECT_EQ(recorder->path(), "(counting)");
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
