// A measured directional spectrum as the sea (WaveKind::directional_table): the Environment's components are the
// window in force, with the table's variance and mean direction; a new window cross-fades in like any change of the
// sea, without allocating; the sea of a window does not depend on the history that led to it.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "marops/core/error.hpp"
#include "marops/models/ocean/directional_spectrum.hpp"
#include "marops/models/ocean/environment.hpp"
#include "ocean_test_angles.hpp"

using namespace marops::models::ocean;

namespace {
using ocean_test::deg;
using ocean_test::pi;
const std::string example = std::string(MAROPS_SOURCE_DIR) + "/scenarios/data/example_directional_spectrum.csv";

std::shared_ptr<const DirectionalSpectrumTable> example_table() {
  return std::make_shared<const DirectionalSpectrumTable>(read_directional_spectrum(example));
}

EnvironmentSettings table_settings(std::shared_ptr<const DirectionalSpectrumTable> table, int per_cell = 1) {
  EnvironmentSettings s;
  s.ramp_time_s = 10.0;
  s.waves[0].directional_table = std::move(table);
  s.waves[0].directional.components_per_cell = per_cell;
  return s;
}

EnvironmentTarget table_target() {
  EnvironmentTarget t;
  t.waves[0].kind = WaveKind::directional_table;
  t.waves[0].hs_m = 1.0;  // not used by a table: the table's own energy is the sea
  return t;
}

double variance(const std::vector<WaveComponent>& c, std::size_t begin, std::size_t end) {
  double v = 0.0;
  for (std::size_t i = begin; i < end; ++i) v += 0.5 * c[i].amplitude * c[i].amplitude;
  return v;
}

std::size_t cells_with_energy(const DirectionalSpectrumTable& t, std::size_t w) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < t.frequencies(); ++i) {
    for (std::size_t j = 0; j < t.directions(); ++j) n += t.cell_energy(w, i, j) > 0.0 ? 1 : 0;
  }
  return n;
}

double mean_direction(const std::vector<WaveComponent>& c) {
  double s = 0.0, co = 0.0;
  for (const auto& x : c) {
    s += x.amplitude * x.amplitude * std::sin(x.direction);
    co += x.amplitude * x.amplitude * std::cos(x.direction);
  }
  return std::atan2(s, co);
}
}  // namespace

TEST(DirectionalSea, ComponentsAreTheWindowInForce) {
  const auto table = example_table();
  ASSERT_EQ(table->windows.size(), 2u);
  Environment env;
  env.configure(table_settings(table), 11);
  env.start(0.0, table_target());
  const auto& c = env.components(0);
  // Every cell with energy is one component.
  EXPECT_EQ(c.size(), cells_with_energy(*table, 0));
  EXPECT_GT(c.size(), 500u);
  // sum a^2 / 2 is the table's integral exactly (amplitudes are sqrt(2 E)): only rounding separates them.
  EXPECT_NEAR(variance(c, 0, c.size()) / table->variance(0), 1.0, 1e-12);
  // Directions are drawn uniformly inside their 10-degree cells: the energy-weighted mean moves from the table's
  // cell-centre mean by the mean of ~300 effective independent offsets of standard deviation 10 deg / sqrt(12),
  // about 0.17 deg; 1 deg is over 5 of those.
  EXPECT_NEAR(std::remainder(mean_direction(c) - table->mean_direction_rad(0, 0.0), 2 * pi) / deg, 0.0, 1.0);
  EXPECT_NEAR(table->mean_direction_rad(0, 0.0) / deg, 200.0, 0.1);  // the example's window 0 (scenarios/data)
  // Deep water: k = omega^2 / g, and the wavenumber vector points the way the wave comes from.
  for (const auto& x : c) {
    ASSERT_NEAR(x.wavenumber, x.omega * x.omega / 9.81, 1e-12 * x.wavenumber);
    ASSERT_NEAR(x.k_north, x.wavenumber * std::cos(x.direction), 1e-12);
  }
}

TEST(DirectionalSea, ANewWindowCrossFadesInWithoutAllocating) {
  const auto table = example_table();
  Environment env;
  env.configure(table_settings(table), 11);
  const EnvironmentTarget target = table_target();
  env.start(0.0, target);
  const std::size_t capacity0 = env.components(0).capacity(), capacity1 = env.components(1).capacity();
  const std::uint64_t generation = env.generation();
  env.update(59.9, target);  // still window 0 (the second window starts at 60 s)
  EXPECT_EQ(env.generation(), generation);
  EXPECT_FALSE(env.wave_ramp_active(59.9));
  env.update(60.0, target);
  EXPECT_EQ(env.generation(), generation + 1);
  EXPECT_TRUE(env.wave_ramp_active(65.0));
  EXPECT_EQ(env.target().waves[0].window, 1);
  // Incoherent cross-fade (new frequencies and directions): energy-preserving weights.
  WaveBlend blends[max_wave_systems];
  ASSERT_EQ(env.wave_blends(65.0, blends), 1);
  EXPECT_FALSE(blends[0].coherent);
  EXPECT_NEAR(blends[0].w_target * blends[0].w_target + blends[0].w_origin * blends[0].w_origin, 1.0, 1e-15);
  EXPECT_NEAR(variance(env.components(1), 0, env.components(1).size()) / table->variance(0), 1.0, 1e-12);
  EXPECT_NEAR(variance(env.components(0), 0, env.components(0).size()) / table->variance(1), 1.0, 1e-12);
  env.update(70.0, target);
  EXPECT_FALSE(env.wave_ramp_active(70.0));
  // The two sets were swapped and refilled within the capacity reserved at configure.
  EXPECT_EQ(env.components(0).capacity() + env.components(1).capacity(), capacity0 + capacity1);
  // Window 1's mean direction is the example's 210 deg.
  EXPECT_NEAR(std::remainder(mean_direction(env.components(0)) - 210.0 * deg, 2 * pi) / deg, 0.0, 1.0);
}

TEST(DirectionalSea, AWindowsSeaDoesNotDependOnTheHistory) {
  const auto table = example_table();
  Environment through, direct, other_seed;
  through.configure(table_settings(table), 5);
  direct.configure(table_settings(table), 5);
  other_seed.configure(table_settings(table), 6);
  through.start(0.0, table_target());
  through.update(60.0, table_target());
  direct.start(75.0, table_target());  // restored or started inside window 1
  other_seed.start(75.0, table_target());
  ASSERT_EQ(through.components(0).size(), direct.components(0).size());
  bool differs_from_other_seed = false;
  for (std::size_t i = 0; i < direct.components(0).size(); ++i) {
    const WaveComponent &a = through.components(0)[i], &b = direct.components(0)[i], &o = other_seed.components(0)[i];
    ASSERT_EQ(a.omega, b.omega);  // bit for bit
    ASSERT_EQ(a.phase, b.phase);
    ASSERT_EQ(a.direction, b.direction);
    ASSERT_EQ(a.amplitude, b.amplitude);
    differs_from_other_seed = differs_from_other_seed || o.phase != b.phase;
  }
  EXPECT_TRUE(differs_from_other_seed);
  // The same time gives the same elevation.
  EXPECT_EQ(through.elevation(80.0, 3.0, -2.0), direct.elevation(80.0, 3.0, -2.0));
}

TEST(DirectionalSea, ComponentsPerCellSplitTheCellEnergy) {
  const auto table = example_table();
  Environment env;
  env.configure(table_settings(table, 3), 2);
  env.start(0.0, table_target());
  EXPECT_EQ(env.components(0).size(), 3u * cells_with_energy(*table, 0));
  EXPECT_NEAR(variance(env.components(0), 0, env.components(0).size()) / table->variance(0), 1.0, 1e-12);
}

TEST(DirectionalSea, RefusesMoreComponentsThanItMayHold) {
  const auto table = example_table();
  // The example's windows repeated until, at 64 components per cell, they hold more than the bound.
  auto big = std::make_shared<DirectionalSpectrumTable>(*table);
  while (big->windows.size() * cells_with_energy(*table, 0) * 64u <= max_directional_components) {
    auto w = big->windows.back();
    w.start_s += 60.0;
    big->windows.push_back(w);
  }
  Environment env;
  try {
    env.configure(table_settings(big, 64), 1);
    FAIL() << "expected a configuration error";
  } catch (const marops::Error& e) {
    EXPECT_EQ(e.category(), marops::ErrorCategory::config);
    EXPECT_NE(std::string(e.what()).find("components over all windows"), std::string::npos) << e.what();
  }
}
