#include "marops/models/ocean/environment.hpp"

#include <algorithm>
#include <cmath>
#include <random>

#include "marops/core/error.hpp"
#include "marops/core/math/constants.hpp"
#include "marops/core/math/uniform.hpp"

namespace marops::models::ocean {

namespace {
using math::pi;
constexpr double gust_f_min_hz = 0.001, gust_f_max_hz = 0.5;

using math::uniform01;

double gust_density(GustSpectrum kind, double f_hz, double u10, double z_m) {
  if (u10 <= 0.0 || f_hz <= 0.0) return 0.0;
  switch (kind) {
    case GustSpectrum::none: return 0.0;
    case GustSpectrum::harris: {
      // Harris (1971), as in DNV-RP-C205 sec. 2.3: L = 1800 m, surface drag coefficient kappa = 0.002.
      const double length = 1800.0, kappa = 0.002;
      const double x = f_hz * length / u10;
      return 4.0 * kappa * u10 * length / std::pow(2.0 + x * x, 5.0 / 6.0);
    }
    case GustSpectrum::norsok: {
      // NORSOK N-003 / Froya spectrum: U0 the 1-hour mean at 10 m, z the height.
      const double n = 0.468;
      const double ft = 172.0 * f_hz * std::pow(z_m / 10.0, 2.0 / 3.0) * std::pow(u10 / 10.0, -0.75);
      return 320.0 * (u10 / 10.0) * (u10 / 10.0) * std::pow(z_m / 10.0, 0.45) /
             std::pow(1.0 + std::pow(ft, n), 5.0 / (3.0 * n));
    }
  }
  return 0.0;
}

double smoothstep(double tau) {
  tau = std::clamp(tau, 0.0, 1.0);
  return tau * tau * (3.0 - 2.0 * tau);
}

void velocity_from(double speed, double direction_from, double* v) {
  // A flow coming from direction chi moves towards chi + pi.
  v[0] = -speed * std::cos(direction_from);
  v[1] = -speed * std::sin(direction_from);
}
}  // namespace

void Environment::configure(const EnvironmentSettings& settings, std::uint64_t seed) {
  for (const auto& w : settings.waves) {
    if (w.components < 1) throw_config("environment: wave_components must be >= 1");
  }
  if (!(settings.omega_min > 0.0) || !(settings.omega_max > settings.omega_min)) {
    throw_config("environment: need 0 < wave_min_frequency < wave_max_frequency");
  }
  if (!(settings.gravity > 0.0)) throw_config("environment: gravity must be > 0");
  settings_ = settings;
  // System 1 and the gusts draw from the instance seed in the order the single-system sea did (waves first); the
  // other systems from independent streams, so that adding one changes neither system 1 nor the gusts.
  std::mt19937_64 rng(seed);
  grids_[0].configure(settings.waves[0], settings.omega_min, settings.omega_max, rng, settings.measured);
  const std::vector<WaveComponent> no_measured;
  for (int k = 1; k < max_wave_systems; ++k) {
    std::mt19937_64 system_rng(WaveSystemGrid::system_seed(seed, k));
    grids_[k].configure(settings.waves[k], settings.omega_min, settings.omega_max, system_rng, no_measured);
  }
  const auto m = static_cast<std::size_t>(std::max(settings.gust_components, 1));
  gust_frequency_hz_.resize(m);
  gust_bin_width_.resize(m);
  gust_phase_.resize(m);
  const double ratio = std::pow(gust_f_max_hz / gust_f_min_hz, 1.0 / static_cast<double>(m));
  for (std::size_t j = 0; j < m; ++j) {
    const double lo = gust_f_min_hz * std::pow(ratio, static_cast<double>(j));
    const double hi = lo * ratio;
    gust_frequency_hz_[j] = lo + uniform01(rng) * (hi - lo);
    gust_bin_width_[j] = hi - lo;
    gust_phase_[j] = 2.0 * pi * uniform01(rng);
  }
  std::size_t capacity = 0;
  for (const auto& g : grids_) capacity += g.capacity();
  for (auto& s : sets_) {
    s.clear();
    s.reserve(capacity);
  }
  gust_from_.assign(m, 0.0);
  gust_to_.assign(m, 0.0);
}

void Environment::build_components(const EnvironmentTarget& t, std::vector<WaveComponent>& out) const {
  out.clear();  // keeps the capacity reserved at configure()
  for (int k = 0; k < max_wave_systems; ++k) grids_[k].append_components(t.waves[k], settings_.gravity, out);
}

void Environment::build_set(const EnvironmentTarget& t, int set) {
  auto& out = sets_[set];
  out.clear();
  for (int k = 0; k < max_wave_systems; ++k) {
    system_begin_[set][k] = out.size();
    grids_[k].append_components(t.waves[k], settings_.gravity, out);
  }
  system_begin_[set][max_wave_systems] = out.size();
}

void Environment::build_gust(double mean_speed, std::vector<double>& out) const {
  for (std::size_t j = 0; j < out.size() && j < gust_frequency_hz_.size(); ++j) {
    const double s = gust_density(settings_.gust, gust_frequency_hz_[j], mean_speed, settings_.gust_height_m);
    out[j] = std::sqrt(2.0 * s * gust_bin_width_[j]);
  }
}

EnvironmentTarget Environment::with_windows(double t, const EnvironmentTarget& target) const {
  EnvironmentTarget out = target;
  for (int k = 0; k < max_wave_systems; ++k) {
    out.waves[k].window = out.waves[k].kind == WaveKind::directional_table ? grids_[k].window_at(t) : 0;
  }
  return out;
}

void Environment::start(double t, const EnvironmentTarget& given) {
  const EnvironmentTarget target = with_windows(t, given);
  target_ = target;
  build_set(target, 0);
  clear_origin_set();
  for (bool& c : coherent_) c = true;
  ++generation_;
  wave_ramp_active_ = false;
  wave_ramp_start_ = t;
  velocity_from(target.current_speed, target.current_direction_rad, current_to_);
  current_from_[0] = current_to_[0];
  current_from_[1] = current_to_[1];
  current_ramp_start_ = -1e300;
  velocity_from(target.wind_speed, target.wind_direction_rad, wind_to_);
  wind_from_[0] = wind_to_[0];
  wind_from_[1] = wind_to_[1];
  wind_ramp_start_ = -1e300;
  build_gust(target.wind_speed, gust_to_);
  gust_from_ = gust_to_;  // same size: no allocation
}

double Environment::ramp_fraction(double t, double t0) const {
  if (settings_.ramp_time_s <= 0.0) return 1.0;
  return smoothstep((t - t0) / settings_.ramp_time_s);
}

double Environment::ramp_rate(double t, double t0) const {
  if (settings_.ramp_time_s <= 0.0) return 0.0;
  const double tau = (t - t0) / settings_.ramp_time_s;
  if (tau <= 0.0 || tau >= 1.0) return 0.0;
  return 6.0 * tau * (1.0 - tau) / settings_.ramp_time_s;
}

void Environment::update(double t, const EnvironmentTarget& given) {
  // A directional table's window in force is part of the target: a new window is a change like any other.
  const EnvironmentTarget desired = with_windows(t, given);
  // Waves: start a ramp on a change, unless a wave ramp is running (the change then waits for its end).
  if (wave_ramp_active_ && !wave_ramp_active(t)) wave_ramp_active_ = false;
  if (!wave_ramp_active_ && !desired.same_waves(target_)) {
    origin_ = target_;
    std::swap(sets_[0], sets_[1]);  // the old target becomes the origin (no allocation)
    std::swap(system_begin_[0], system_begin_[1]);
    build_set(desired, 0);
    const auto& a = sets_[0];
    const auto& b = sets_[1];
    for (int k = 0; k < max_wave_systems; ++k) {
      // Coherent: the system's components keep their frequencies, phases and directions (an amplitude-only change).
      const std::size_t a0 = system_begin_[0][k], n = system_begin_[0][k + 1] - a0, b0 = system_begin_[1][k];
      bool coherent = n == system_begin_[1][k + 1] - b0;
      for (std::size_t i = 0; coherent && i < n; ++i) {
        const WaveComponent &x = a[a0 + i], &y = b[b0 + i];
        coherent = x.omega == y.omega && x.phase == y.phase && x.direction == y.direction;
      }
      coherent_[k] = coherent;
      target_.waves[k] = desired.waves[k];
    }
    wave_ramp_start_ = t;
    ++generation_;
    wave_ramp_active_ = settings_.ramp_time_s > 0.0;
    if (!wave_ramp_active_) clear_origin_set();
  }
  // Current: blend the NED vector from its value now.
  if (desired.current_speed != target_.current_speed || desired.current_direction_rad != target_.current_direction_rad) {
    double vn, ve, an, ae;
    current_ned(t, vn, ve, an, ae);
    current_from_[0] = vn;
    current_from_[1] = ve;
    velocity_from(desired.current_speed, desired.current_direction_rad, current_to_);
    current_ramp_start_ = t;
    target_.current_speed = desired.current_speed;
    target_.current_direction_rad = desired.current_direction_rad;
  }
  // Wind: the mean vector and the gust amplitudes blend from their values now.
  if (desired.wind_speed != target_.wind_speed || desired.wind_direction_rad != target_.wind_direction_rad) {
    const double s = ramp_fraction(t, wind_ramp_start_);
    for (int i = 0; i < 2; ++i) wind_from_[i] += s * (wind_to_[i] - wind_from_[i]);
    for (std::size_t j = 0; j < gust_from_.size(); ++j) gust_from_[j] += s * (gust_to_[j] - gust_from_[j]);
    velocity_from(desired.wind_speed, desired.wind_direction_rad, wind_to_);
    build_gust(desired.wind_speed, gust_to_);
    wind_ramp_start_ = t;
    target_.wind_speed = desired.wind_speed;
    target_.wind_direction_rad = desired.wind_direction_rad;
  }
}

void Environment::clear_origin_set() {
  sets_[1].clear();
  for (std::size_t& b : system_begin_[1]) b = 0;
}

void Environment::rebuild_components() {
  build_set(target_, 0);
  if (wave_ramp_active_) {
    build_set(origin_, 1);
  } else {
    clear_origin_set();
  }
  ++generation_;
}

int Environment::wave_blends(double t, WaveBlend (&out)[max_wave_systems]) const {
  if (!wave_ramp_active(t)) {
    out[0] = WaveBlend{0, sets_[0].size(), 0, 0, 1.0, 0.0, true};
    return 1;
  }
  const double s = ramp_fraction(t, wave_ramp_start_);
  int count = 0;
  for (int k = 0; k < max_wave_systems; ++k) {
    WaveBlend b;
    b.target_begin = system_begin_[0][k];
    b.target_end = system_begin_[0][k + 1];
    if (!(target_.waves[k] == origin_.waves[k])) {  // changed: it ramps; unchanged: set 0 alone, weight 1
      b.origin_begin = system_begin_[1][k];
      b.origin_end = system_begin_[1][k + 1];
      b.coherent = coherent_[k];
      if (b.coherent) {
        b.w_target = s;
        b.w_origin = 1.0 - s;
      } else {
        b.w_target = std::sin(0.5 * pi * s);
        b.w_origin = std::cos(0.5 * pi * s);
      }
    }
    if (b.target_end > b.target_begin || b.origin_end > b.origin_begin) out[count++] = b;
  }
  return count;
}

bool Environment::origin_phases_needed(double t) const {
  WaveBlend blends[max_wave_systems];
  const int n = wave_blends(t, blends);
  for (int i = 0; i < n; ++i) {
    if (!blends[i].coherent && blends[i].w_origin != 0.0 && blends[i].origin_end > blends[i].origin_begin) return true;
  }
  return false;
}

namespace {

// The elevation of the two component sets, each system blended by its WaveBlend; cosine(set, i) is the cosine of
// component i's phase. Coherent systems share their phases, so only set 0's are read for them.
template <class Cosine>
double blended_elevation(const std::vector<WaveComponent> (&sets)[2], const WaveBlend* blends, int count,
                         Cosine&& cosine) {
  double eta = 0.0;
  const auto& a = sets[0];
  const auto& b = sets[1];
  for (int k = 0; k < count; ++k) {
    const WaveBlend& w = blends[k];
    if (w.w_origin == 0.0 || w.coherent) {
      const bool blend = w.w_origin != 0.0;
      for (std::size_t i = w.target_begin; i < w.target_end; ++i) {
        const double amp = blend ? w.w_target * a[i].amplitude + w.w_origin * b[w.origin_begin + i - w.target_begin].amplitude
                                 : a[i].amplitude;
        eta += amp * cosine(0, i);
      }
      continue;
    }
    for (std::size_t i = w.target_begin; i < w.target_end; ++i) eta += w.w_target * a[i].amplitude * cosine(0, i);
    for (std::size_t i = w.origin_begin; i < w.origin_end; ++i) eta += w.w_origin * b[i].amplitude * cosine(1, i);
  }
  return eta;
}

}  // namespace

double Environment::elevation(double t, double north, double east) const {
  WaveBlend blends[max_wave_systems];
  const int count = wave_blends(t, blends);
  return blended_elevation(sets_, blends, count, [&](int set, std::size_t i) {
    const WaveComponent& c = sets_[set][i];
    return std::cos(c.omega * t + c.k_north * north + c.k_east * east + c.phase);
  });
}

double Environment::elevation_from_phases(double t, const double* cos_set0, const double* cos_set1) const {
  WaveBlend blends[max_wave_systems];
  const int count = wave_blends(t, blends);
  return blended_elevation(sets_, blends, count,
                           [&](int set, std::size_t i) { return set == 0 ? cos_set0[i] : cos_set1[i]; });
}

void Environment::current_ned(double t, double& vn, double& ve, double& an, double& ae) const {
  const double s = ramp_fraction(t, current_ramp_start_);
  const double r = ramp_rate(t, current_ramp_start_);
  vn = current_from_[0] + s * (current_to_[0] - current_from_[0]);
  ve = current_from_[1] + s * (current_to_[1] - current_from_[1]);
  an = r * (current_to_[0] - current_from_[0]);
  ae = r * (current_to_[1] - current_from_[1]);
}

void Environment::wind_ned(double t, double& vn, double& ve) const {
  const double s = ramp_fraction(t, wind_ramp_start_);
  vn = wind_from_[0] + s * (wind_to_[0] - wind_from_[0]);
  ve = wind_from_[1] + s * (wind_to_[1] - wind_from_[1]);
  if (settings_.gust == GustSpectrum::none) return;
  const double speed = std::hypot(vn, ve);
  if (speed <= 0.0) return;
  double gust = 0.0;
  for (std::size_t j = 0; j < gust_to_.size(); ++j) {
    const double b = gust_from_[j] + s * (gust_to_[j] - gust_from_[j]);
    gust += b * std::cos(2.0 * pi * gust_frequency_hz_[j] * t + gust_phase_[j]);
  }
  vn += gust * vn / speed;
  ve += gust * ve / speed;
}

}  // namespace marops::models::ocean
