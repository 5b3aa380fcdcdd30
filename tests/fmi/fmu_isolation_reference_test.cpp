// The Reference FMUs (FMI 2.0 and 3.0) run isolated in the host process give the values they give in process, bit
// for bit: every variable of every core type read after every step, each model to its default stop time, and
// VanDerPol's saved and restored state (where the FMU can). Skipped, saying so, without ../shared/fmus.
#include <cstring>

#include "marops/core/error.hpp"

#include "fmu_isolation_support.hpp"

namespace {

using fmu_test::Fmu;
using fmu_test::reference_fmu;
using marops::fmi::Isolation;
using marops::VariableType;

constexpr marops::time_ns step = 10'000'000;  // 10 ms

// Every variable's value after each of 100 steps, as text of its bytes (doubles as their bits).
std::vector<std::string> trajectory(const std::string& path, Isolation isolation, bool save_restore) {
  Fmu f(path, 1.0, "ref", isolation);
  f.initialize();
  std::vector<std::string> out;
  marops::ComponentState saved;
  marops::time_ns t = 0;
  for (int i = 0; i < 100; ++i) {
    if (save_restore && i == 30) saved = f.component().save_state();
    if (save_restore && i == 60) {
      f.component().restore_state(saved);  // back to t = 0.3 s
      t = 30 * step;
    }
    f.component().do_step(t, step);
    t += step;
    std::string row;
    for (const auto& v : f.component().description().variables) {
      try {
        switch (v.type) {
        case VariableType::real: {
          const double x = f.real(v.name);
          row.append(reinterpret_cast<const char*>(&x), sizeof x);
          break;
        }
        case VariableType::integer: row += std::to_string(f.integer(v.name)); break;
        case VariableType::boolean: row += f.boolean(v.name) ? "1" : "0"; break;
        case VariableType::string: row += f.text(v.name); break;
        }
      } catch (const marops::Error& e) {  // a variable the FMU refuses to give: refused alike both ways
        row += e.what();
      }
      row += '|';
    }
    out.push_back(row);
  }
  f.component().terminate();
  return out;
}

}  // namespace

class IsolatedReferenceFmus : public ::testing::TestWithParam<int> {};

TEST_P(IsolatedReferenceFmus, GiveTheInProcessValuesBitForBit) {
  const int version = GetParam();
  for (const char* model : {"BouncingBall", "Dahlquist", "Feedthrough", "Resource", "Stair", "VanDerPol"}) {
    const std::string path = reference_fmu(version, model);
    FMU_OR_SKIP(path);
    const bool save_restore = std::string(model) == "VanDerPol";
    const auto in_process = trajectory(path, Isolation::in_process, save_restore);
    const auto isolated = trajectory(path, Isolation::process, save_restore);
    ASSERT_EQ(in_process.size(), isolated.size()) << model;
    for (std::size_t i = 0; i < in_process.size(); ++i) {
      ASSERT_EQ(in_process[i], isolated[i]) << model << " FMI " << version << " after step " << i + 1;
    }
  }
  EXPECT_TRUE(fmu_test::no_child_left());
}

INSTANTIATE_TEST_SUITE_P(Fmi2And3, IsolatedReferenceFmus, ::testing::Values(2, 3));
