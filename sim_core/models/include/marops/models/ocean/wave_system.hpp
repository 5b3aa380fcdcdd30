#pragma once
// One wave system of the sea state (docs/models/ocean.md, "Wave systems"): its spectrum kind, Hs, Tp and mean
// direction (the target, which may change during a run), and its fixed settings: number of components, JONSWAP gamma,
// directional spreading and its exponent, frequency discretisation, custom table and measured directional spectrum.
// WaveSystemGrid holds the random numbers a system draws once at configure() (three per component: frequency inside
// its bin, phase, direction quantile; for a directional spectrum every window's components) and turns a target into
// wave components without allocating.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <random>
#include <vector>

#include "marops/models/ocean/directional_components.hpp"
#include "marops/models/ocean/spectrum.hpp"

namespace marops::models::ocean {

// The sea state is a list of this many wave systems (system 1 is the vessel's wave_* variables, the others
// wave2_*, wave3_*): a wind sea and a swell is the common combined sea, and a third system covers a second swell or
// a crossing wind sea on top (one Torsethaugen system is itself a combined sea and swell).
constexpr int max_wave_systems = 3;

enum class WaveKind : int {
  calm = 0,
  jonswap = 1,
  pierson_moskowitz = 2,
  regular = 3,
  custom_table = 4,
  measured = 5,  // system 1 only
  torsethaugen = 6,
  directional_table = 7  // a measured directional spectrum E(f, theta) in time windows (directional_spectrum.hpp)
};
// How the frequency grid [omega_min, omega_max] is split into bins (one component per bin, its frequency drawn
// uniformly inside the bin): equal widths, or equal energy of the system's spectrum (narrow bins at the peak).
enum class Discretisation : int { equal_frequency = 0, equal_energy = 1 };

struct WaveComponent {
  double omega = 0.0;        // rad/s
  double wavenumber = 0.0;   // rad/m
  double amplitude = 0.0;    // m
  double phase = 0.0;        // rad
  double direction = 0.0;    // coming from, rad clockwise from north
  double k_north = 0.0;      // k cos(direction)
  double k_east = 0.0;       // k sin(direction)
};

// What a system is at a time: the inputs that may change during a run, and (directional_table) the window of the
// measured spectrum in force, which the Environment sets from the time.
struct WaveSystemTarget {
  WaveKind kind = WaveKind::calm;
  double hs_m = 0.0, tp_s = 10.0, direction_rad = 0.0;
  int window = 0;  // 0-based window of the directional table; 0 for every other kind
  bool operator==(const WaveSystemTarget& o) const {
    return kind == o.kind && hs_m == o.hs_m && tp_s == o.tp_s && direction_rad == o.direction_rad &&
           window == o.window;
  }
};

// What a system is for the whole run (parameters).
struct WaveSystemSettings {
  int components = 100;
  double gamma = 3.3;                             // JONSWAP peak enhancement
  Spreading spreading = Spreading::long_crested;
  double spreading_s = 10.0;                      // cos-2s exponent s
  double spreading_n = 4.0;                       // cos^n exponent n
  Discretisation discretisation = Discretisation::equal_frequency;
  SpectrumTable custom_table;                     // for WaveKind::custom_table
  // For WaveKind::directional_table: the measured spectrum (null: none) and how its cells become components
  // (components per cell; the heading the table's directions are measured from, for a heading-relative table).
  std::shared_ptr<const DirectionalSpectrumTable> directional_table;
  DirectionalDiscretisation directional;
};

// The most components all windows of a directional table may hold together (every window is discretised at
// configure): 2 million components are about 64 MB.
constexpr std::size_t max_directional_components = 2000000;

// The random grid of one system and the construction of its components.
class WaveSystemGrid {
 public:
  // Draws 3 uniforms per component from rng, in the order frequency, phase, direction (the order today's single
  // system used, so that system 1 keeps its draws). measured (system 1 only) holds the harmonics of a measured record.
  // Throws Error(config) for an inconsistent setting.
  void configure(const WaveSystemSettings& settings, double omega_min, double omega_max, std::mt19937_64& rng,
                 const std::vector<WaveComponent>& measured);
  // The most components append_components can add (what a component set must reserve for this system).
  std::size_t capacity() const { return capacity_; }
  // Appends the components of target t to out without allocating when out has room for capacity() more.
  void append_components(const WaveSystemTarget& t, double gravity, std::vector<WaveComponent>& out) const;
  // The spectral density of target t (m^2 s/rad; kinds jonswap, pierson_moskowitz, custom_table, torsethaugen;
  // 0 for the others), the custom table scaled to Hs^2/16 when Hs > 0.
  double density(const WaveSystemTarget& t, double omega_rad_s) const;
  // The bin edges (size components + 1) the system uses for target t (equal widths or equal energy).
  void bin_edges(const WaveSystemTarget& t, std::vector<double>& edges) const;
  // The window of the directional table in force at time t (0 without a table).
  int window_at(double t_s) const;
  const WaveSystemSettings& settings() const { return settings_; }

  // Seed of the independent stream of system `index` (>= 1; system 0 draws from the scenario seed itself).
  static std::uint64_t system_seed(std::uint64_t seed, int index);
  // Fine intervals of the cumulative spectrum from which equal-energy edges are interpolated.
  static constexpr int energy_table_intervals = 4096;

 private:
  void configure_directional_table(std::mt19937_64& rng);
  double table_scale(const WaveSystemTarget& t) const;
  double density(const WaveSystemTarget& t, double omega_rad_s, double table_scale) const;
  WaveSystemSettings settings_;
  double omega_min_ = 0.2, omega_max_ = 3.0;
  std::vector<WaveComponent> measured_;
  std::size_t capacity_ = 1;
  std::vector<double> u_frequency_, equal_omega_, phase_, offset_;
  double regular_phase_ = 0.0;  // regular waves: crest at the NED origin at t = 0
  // directional table: the components of every window, window w in [table_begin_[w], table_begin_[w + 1])
  std::vector<DirectionalComponent> table_components_;
  std::vector<std::size_t> table_begin_;
  // scratch of append_components for equal-energy bins (sized at configure: no allocation later)
  mutable std::vector<double> edges_, cumulative_;
};

}  // namespace marops::models::ocean
