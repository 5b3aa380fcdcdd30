#pragma once
// The ocean environment used inside the vessel model: irregular or regular waves, current and wind with optional
// gusts, and smooth ramps when the sea state changes during a run (docs/models/ocean.md).
//
// Direction convention (waves, wind and current alike): the direction the wave / wind / current is COMING FROM,
// clockwise from north, in radians. A wave component coming from chi propagates towards chi + pi; its elevation at
// the NED point (n, e) is  a cos(omega t + k (n cos chi + e sin chi) + phase).
//
// Waves are N components (frequency, wavenumber, amplitude, phase, direction). For the spectral kinds (JONSWAP, PM,
// custom table) the frequency grid [omega_min, omega_max] is split into N equal bins and each frequency is drawn
// uniformly inside its bin; phases are uniform in [0, 2 pi); with spreading, each component gets its own direction
// offset drawn from the spreading distribution. All draws come from std::mt19937_64 seeded with the instance seed,
// once at configure(): the same seed gives the same sea, bit for bit.
//
// Ramps: a change of the target (Hs, Tp, direction, kind, current, wind) starts a ramp of ramp_time seconds with a
// smoothstep s(t). When only amplitudes change (same frequencies, directions and phases: Hs, Tp, gamma, spectral
// kind among 0/1/2/4) the amplitudes blend linearly, a = (1 - s) a_from + s a_to; otherwise (direction, regular or
// measured waves) the two component sets cross-fade with energy-preserving weights cos(pi s / 2), sin(pi s / 2).
// A wave change that arrives during a wave ramp waits until that ramp has ended. Current and wind blend their NED
// vectors from the value at the change. No allocation after configure().
#include <cstdint>
#include <string>
#include <vector>

#include "marops/models/ocean/spectrum.hpp"

namespace marops::models::ocean {

enum class WaveKind : int { calm = 0, jonswap = 1, pierson_moskowitz = 2, regular = 3, custom_table = 4, measured = 5 };
enum class GustSpectrum : int { none = 0, harris = 1, norsok = 2 };

struct WaveComponent {
  double omega = 0.0;        // rad/s
  double wavenumber = 0.0;   // rad/m
  double amplitude = 0.0;    // m
  double phase = 0.0;        // rad
  double direction = 0.0;    // coming from, rad clockwise from north
  double k_north = 0.0;      // k cos(direction)
  double k_east = 0.0;       // k sin(direction)
};

struct EnvironmentSettings {
  int wave_components = 100;
  double omega_min = 0.2, omega_max = 3.0;  // rad/s
  double gamma = 3.3;
  Spreading spreading = Spreading::long_crested;
  double spreading_s = 10.0;
  double gravity = 9.81;
  double ramp_time_s = 10.0;
  SpectrumTable custom_table;                 // for WaveKind::custom_table
  std::vector<WaveComponent> measured;        // for WaveKind::measured: omega, amplitude, phase (measured_waves.hpp)
  GustSpectrum gust = GustSpectrum::none;
  int gust_components = 50;
  double gust_height_m = 10.0;  // reference height of the mean wind speed
};

struct EnvironmentTarget {
  WaveKind kind = WaveKind::calm;
  double hs_m = 0.0, tp_s = 10.0, wave_direction_rad = 0.0;
  double current_speed = 0.0, current_direction_rad = 0.0;
  double wind_speed = 0.0, wind_direction_rad = 0.0;
  bool same_waves(const EnvironmentTarget& o) const {
    return kind == o.kind && hs_m == o.hs_m && tp_s == o.tp_s && wave_direction_rad == o.wave_direction_rad;
  }
};

class Environment {
 public:
  // Draws the random grids and allocates every buffer. Throws Error(config) for an inconsistent setting.
  void configure(const EnvironmentSettings& settings, std::uint64_t seed);
  // Sets the environment at t without a ramp (initialize, reset).
  void start(double t, const EnvironmentTarget& target);
  // Called at each step boundary with the (possibly changed) target; starts a ramp on a change. Does not allocate.
  void update(double t, const EnvironmentTarget& target);

  // The two component sets: 0 the ramp target (the only one outside a ramp), 1 the ramp origin.
  const std::vector<WaveComponent>& components(int set) const { return sets_[set]; }
  // Amplitude weights of the two sets at time t (set 1 weight is 0 outside a ramp). When the sets share their
  // geometry (amplitude-only ramp), the effective amplitude is w0 a0 + w1 a1 with the same phase: see coherent().
  void wave_weights(double t, double& w_target, double& w_origin) const;
  bool coherent() const { return coherent_; }
  bool wave_ramp_active(double t) const { return wave_ramp_active_ && t < wave_ramp_start_ + settings_.ramp_time_s; }
  std::size_t component_count() const { return sets_[0].size(); }
  // Incremented whenever the component sets change (start, the start of a wave ramp): users may cache per-component
  // data until it changes.
  std::uint64_t generation() const { return generation_; }

  // Elevation (m) at the NED point (north, east) at time t.
  double elevation(double t, double north, double east) const;
  // The same elevation from the cosines of the components' phases at that point (cos_set0[i] for sets_[0], cos_set1
  // for sets_[1], read only when the origin set enters incoherently), e.g. from a WavePhasors evaluation.
  double elevation_from_phases(double t, const double* cos_set0, const double* cos_set1) const;
  // Current velocity in NED (m/s, the direction the water moves TO is direction + pi) and its time derivative.
  void current_ned(double t, double& v_north, double& v_east, double& a_north, double& a_east) const;
  // Wind velocity in NED (air moving, m/s) including the gust along the mean direction.
  void wind_ned(double t, double& v_north, double& v_east) const;
  const EnvironmentTarget& target() const { return target_; }
  const EnvironmentSettings& settings() const { return settings_; }

  // The mutable state (targets, ramp times and blend vectors), for the declared state of the component that owns the
  // environment: declare(name, member pointer) for each. After those members were restored, rebuild_components()
  // rebuilds the component sets from the targets (deterministic) and bumps generation().
  template <class Declare>
  void declare_state(Declare&& declare) {
    declare_target(declare, "target.", target_);
    declare_target(declare, "origin.", origin_);
    declare("coherent", &coherent_);
    declare("wave_ramp_active", &wave_ramp_active_);
    declare("wave_ramp_start", &wave_ramp_start_);
    declare("current_from", current_from_, 2);
    declare("current_to", current_to_, 2);
    declare("current_ramp_start", &current_ramp_start_);
    declare("wind_from", wind_from_, 2);
    declare("wind_to", wind_to_, 2);
    declare("wind_ramp_start", &wind_ramp_start_);
    declare("gust_from", &gust_from_);
    declare("gust_to", &gust_to_);
  }
  void rebuild_components();

  // Builds the component set for a target into out (sized to the grid). Public for tests.
  void build_components(const EnvironmentTarget& target, std::vector<WaveComponent>& out) const;
  // Gust amplitudes for a mean speed into out (size gust_components). Public for tests.
  void build_gust(double mean_speed, std::vector<double>& out) const;

 private:
  template <class Declare>
  static void declare_target(Declare& declare, const std::string& prefix, EnvironmentTarget& t) {
    declare(prefix + "kind", &t.kind);
    declare(prefix + "hs", &t.hs_m);
    declare(prefix + "tp", &t.tp_s);
    declare(prefix + "wave_direction", &t.wave_direction_rad);
    declare(prefix + "current_speed", &t.current_speed);
    declare(prefix + "current_direction", &t.current_direction_rad);
    declare(prefix + "wind_speed", &t.wind_speed);
    declare(prefix + "wind_direction", &t.wind_direction_rad);
  }
  double ramp_fraction(double t, double t0) const;
  double ramp_rate(double t, double t0) const;
  EnvironmentSettings settings_;
  // grids drawn at configure()
  std::vector<double> grid_omega_, grid_bin_width_, grid_phase_, grid_offset_;
  double regular_phase_ = 0.0;
  std::vector<double> gust_frequency_hz_, gust_bin_width_, gust_phase_;
  // state
  EnvironmentTarget target_, origin_;  // origin_: the waves the running ramp started from
  std::vector<WaveComponent> sets_[2];
  bool coherent_ = true;
  std::uint64_t generation_ = 0;
  bool wave_ramp_active_ = false;
  double wave_ramp_start_ = 0.0;
  // current and wind: NED vectors from / to and ramp start
  double current_from_[2] = {0, 0}, current_to_[2] = {0, 0}, current_ramp_start_ = -1e300;
  double wind_from_[2] = {0, 0}, wind_to_[2] = {0, 0}, wind_ramp_start_ = -1e300;
  std::vector<double> gust_from_, gust_to_;
};

}  // namespace marops::models::ocean
