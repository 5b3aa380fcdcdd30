#pragma once
// The ocean environment used inside the vessel model: irregular or regular waves, current and wind with optional
// gusts, and smooth ramps when the sea state changes during a run (docs/models/ocean.md).
//
// Direction convention (waves, wind and current alike): the direction the wave / wind / current is COMING FROM,
// clockwise from north, in radians. A wave component coming from chi propagates towards chi + pi; its elevation at
// the NED point (n, e) is  a cos(omega t + k (n cos chi + e sin chi) + phase).
//
// Waves: a list of max_wave_systems wave systems (wave_system.hpp), each N_k components (frequency, wavenumber,
// amplitude, phase, direction) drawn once at configure() from its own random stream (system 1 from the instance
// seed, exactly as the single system before; the others from seeds mixed with their index): the same seed gives the
// same sea, bit for bit. The two component sets below hold the systems' components one after the other.
//
// Measured directional spectra (kind directional_table): every window's components are drawn at configure(); the
// window in force at t (the last one starting at or before t) is part of the target, so a new window cross-fades in
// like any other change of the sea.
//
// Ramps: a change of the target (any system's Hs, Tp, direction, kind, window; current, wind) starts a ramp of ramp_time
// seconds with a smoothstep s(t). All wave systems ramp together, each in its own way: a system that did not change
// keeps its components; one whose amplitudes only changed (same frequencies, directions and phases: Hs, Tp, gamma,
// spectral kind among 0/1/2/4/6 on equal-frequency bins) blends them linearly, a = (1 - s) a_from + s a_to; any
// other (direction, regular or measured waves, equal-energy bins that moved) cross-fades its old and new components
// with energy-preserving weights cos(pi s / 2), sin(pi s / 2). A wave change that arrives during a wave ramp waits
// until that ramp has ended. Current and wind blend their NED vectors from the value at the change. No allocation
// after configure().
#include <cstdint>
#include <string>
#include <vector>

#include "marops/models/ocean/spectrum.hpp"
#include "marops/models/ocean/wave_system.hpp"

namespace marops::models::ocean {

enum class GustSpectrum : int { none = 0, harris = 1, norsok = 2 };

struct EnvironmentSettings {
  WaveSystemSettings waves[max_wave_systems];  // waves[0]: system 1
  double omega_min = 0.2, omega_max = 3.0;  // rad/s, the frequency grid of every system
  double gravity = 9.81;
  double ramp_time_s = 10.0;
  std::vector<WaveComponent> measured;        // system 1, WaveKind::measured: omega, amplitude, phase (measured_waves.hpp)
  GustSpectrum gust = GustSpectrum::none;
  int gust_components = 50;
  double gust_height_m = 10.0;  // reference height of the mean wind speed
};

struct EnvironmentTarget {
  WaveSystemTarget waves[max_wave_systems];  // waves[0]: system 1
  double current_speed = 0.0, current_direction_rad = 0.0;
  double wind_speed = 0.0, wind_direction_rad = 0.0;
  bool same_waves(const EnvironmentTarget& o) const {
    for (int k = 0; k < max_wave_systems; ++k) {
      if (!(waves[k] == o.waves[k])) return false;
    }
    return true;
  }
};

// One wave system's share of the two component sets at a time t: its components [target_begin, target_end) of
// set 0 with weight w_target and [origin_begin, origin_end) of set 1 with weight w_origin. When coherent, the two
// ranges have the same geometry and the system's amplitude is w_target a0_i + w_origin a1_i on set 0's phases.
struct WaveBlend {
  std::size_t target_begin = 0, target_end = 0;
  std::size_t origin_begin = 0, origin_end = 0;
  double w_target = 1.0, w_origin = 0.0;
  bool coherent = true;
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
  // How the sets enter at time t: out[0..count) with count returned. Outside a ramp one blend covers all of set 0
  // (weight 1); during a ramp one per system that has components in either set.
  int wave_blends(double t, WaveBlend (&out)[max_wave_systems]) const;
  // True when some blend at t reads set 1's own phases (an incoherent system with a nonzero origin weight).
  bool origin_phases_needed(double t) const;
  bool wave_ramp_active(double t) const { return wave_ramp_active_ && t < wave_ramp_start_ + settings_.ramp_time_s; }
  std::size_t component_count() const { return sets_[0].size(); }
  // Incremented whenever the component sets change (start, the start of a wave ramp): users may cache per-component
  // data until it changes.
  std::uint64_t generation() const { return generation_; }

  // Elevation (m) at the NED point (north, east) at time t.
  double elevation(double t, double north, double east) const;
  // The same elevation from the cosines of the components' phases at that point (cos_set0[i] for sets_[0], cos_set1
  // for sets_[1], read only when origin_phases_needed(t)), e.g. from a WavePhasors evaluation.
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
    declare("coherent", &coherent_[0]);
    for (int k = 1; k < max_wave_systems; ++k) declare(system_prefix(k) + "coherent", &coherent_[k]);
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

  // Builds the component set for a target into out (all systems one after the other; without allocating when out
  // has the reserved capacity). Public for tests.
  void build_components(const EnvironmentTarget& target, std::vector<WaveComponent>& out) const;
  // The grid of system k (0-based): its settings, bin edges and spectral density. Public for tests.
  const WaveSystemGrid& system(int k) const { return grids_[k]; }
  // "wave2." for k = 1 etc.: the prefix of system k's state names (system 1 keeps the names it had alone).
  static std::string system_prefix(int k) { return k == 0 ? std::string() : "wave" + std::to_string(k + 1) + "."; }
  // Gust amplitudes for a mean speed into out (size gust_components). Public for tests.
  void build_gust(double mean_speed, std::vector<double>& out) const;

 private:
  template <class Declare>
  static void declare_target(Declare& declare, const std::string& prefix, EnvironmentTarget& t) {
    for (int k = 0; k < max_wave_systems; ++k) {
      const std::string p = prefix + system_prefix(k);
      declare(p + "kind", &t.waves[k].kind);
      declare(p + "hs", &t.waves[k].hs_m);
      declare(p + "tp", &t.waves[k].tp_s);
      declare(p + "wave_direction", &t.waves[k].direction_rad);
      declare(p + "window", &t.waves[k].window);
    }
    declare(prefix + "current_speed", &t.current_speed);
    declare(prefix + "current_direction", &t.current_direction_rad);
    declare(prefix + "wind_speed", &t.wind_speed);
    declare(prefix + "wind_direction", &t.wind_direction_rad);
  }
  // The target with each directional-table system's window set to the one in force at t (0 for other kinds).
  EnvironmentTarget with_windows(double t, const EnvironmentTarget& target) const;
  double ramp_fraction(double t, double t0) const;
  double ramp_rate(double t, double t0) const;
  EnvironmentSettings settings_;
  // Fills sets_[set] and its system offsets from a target.
  void build_set(const EnvironmentTarget& target, int set);
  void clear_origin_set();
  // grids drawn at configure()
  WaveSystemGrid grids_[max_wave_systems];
  std::vector<double> gust_frequency_hz_, gust_bin_width_, gust_phase_;
  // state
  EnvironmentTarget target_, origin_;  // origin_: the waves the running ramp started from
  std::vector<WaveComponent> sets_[2];
  std::size_t system_begin_[2][max_wave_systems + 1] = {};  // system k's components: [begin[k], begin[k + 1])
  bool coherent_[max_wave_systems] = {};  // per system, during a ramp (start() sets them)
  std::uint64_t generation_ = 0;
  bool wave_ramp_active_ = false;
  double wave_ramp_start_ = 0.0;
  // current and wind: NED vectors from / to and ramp start
  double current_from_[2] = {0, 0}, current_to_[2] = {0, 0}, current_ramp_start_ = -1e300;
  double wind_from_[2] = {0, 0}, wind_to_[2] = {0, 0}, wind_ramp_start_ = -1e300;
  std::vector<double> gust_from_, gust_to_;
};

}  // namespace marops::models::ocean
