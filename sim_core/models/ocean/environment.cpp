#include "marops/models/ocean/environment.hpp"

#include <algorithm>
#include <cmath>
#include <random>

#include "marops/core/error.hpp"
#include "marops/core/math/constants.hpp"

namespace marops::models::ocean {

namespace {
using math::pi;
constexpr double gust_f_min_hz = 0.001, gust_f_max_hz = 0.5;

// Uniform in [0, 1) from the top 53 bits: the same on every platform (std::uniform_real_distribution is not).
double uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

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
  if (settings.wave_components < 1) throw_config("environment: wave_components must be >= 1");
  if (!(settings.omega_min > 0.0) || !(settings.omega_max > settings.omega_min)) {
    throw_config("environment: need 0 < wave_min_frequency < wave_max_frequency");
  }
  if (!(settings.gravity > 0.0)) throw_config("environment: gravity must be > 0");
  settings_ = settings;
  std::mt19937_64 rng(seed);
  const SpreadingSampler sampler(settings.spreading, settings.spreading_s);
  const auto n = static_cast<std::size_t>(settings.wave_components);
  grid_omega_.resize(n);
  grid_bin_width_.assign(n, (settings.omega_max - settings.omega_min) / static_cast<double>(n));
  grid_phase_.resize(n);
  grid_offset_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    // Three draws per component, always in this order, so that a spreading change does not move the phases.
    const double u_frequency = uniform01(rng), u_phase = uniform01(rng), u_direction = uniform01(rng);
    grid_omega_[i] = settings.omega_min + (static_cast<double>(i) + u_frequency) * grid_bin_width_[i];
    grid_phase_[i] = 2.0 * pi * u_phase;
    grid_offset_[i] = sampler.offset(u_direction);
  }
  regular_phase_ = 0.0;  // regular waves: crest at the NED origin at t = 0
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
  const std::size_t capacity = std::max<std::size_t>({n, settings.measured.size(), 1});
  for (auto& s : sets_) {
    s.clear();
    s.reserve(capacity);
  }
  gust_from_.assign(m, 0.0);
  gust_to_.assign(m, 0.0);
}

void Environment::build_components(const EnvironmentTarget& t, std::vector<WaveComponent>& out) const {
  out.clear();  // keeps the capacity reserved at configure()
  const double g = settings_.gravity;
  auto add = [&](double omega, double amplitude, double phase, double direction) {
    WaveComponent c;
    c.omega = omega;
    c.wavenumber = deep_water_wavenumber(omega, g);
    c.amplitude = amplitude;
    c.phase = phase;
    c.direction = direction;
    c.k_north = c.wavenumber * std::cos(direction);
    c.k_east = c.wavenumber * std::sin(direction);
    out.push_back(c);
  };
  switch (t.kind) {
    case WaveKind::calm: return;
    case WaveKind::jonswap:
    case WaveKind::pierson_moskowitz:
    case WaveKind::custom_table: {
      if (t.kind != WaveKind::custom_table && t.hs_m <= 0.0) return;
      double table_scale = 1.0;
      if (t.kind == WaveKind::custom_table) {
        const double m0 = settings_.custom_table.zeroth_moment();
        if (t.hs_m > 0.0 && m0 > 0.0) table_scale = t.hs_m * t.hs_m / 16.0 / m0;
      }
      auto density = [&](double w) {
        if (t.kind == WaveKind::jonswap) return jonswap_density(w, t.hs_m, t.tp_s, settings_.gamma);
        if (t.kind == WaveKind::pierson_moskowitz) return pierson_moskowitz_density(w, t.hs_m, t.tp_s);
        return table_scale * settings_.custom_table.density_at(w);
      };
      for (std::size_t i = 0; i < grid_omega_.size(); ++i) {
        // The component carries the energy of its whole bin (Simpson, 16 intervals), so that the variance of the
        // sea equals the integral of S over the grid whatever frequency was drawn inside the bin.
        const double lo = settings_.omega_min + static_cast<double>(i) * grid_bin_width_[i];
        const double h = grid_bin_width_[i] / 16.0;
        double energy = density(lo) + density(lo + 16.0 * h);
        for (int j = 1; j < 16; ++j) energy += (j % 2 ? 4.0 : 2.0) * density(lo + j * h);
        energy *= h / 3.0;
        add(grid_omega_[i], std::sqrt(2.0 * energy), grid_phase_[i], t.wave_direction_rad + grid_offset_[i]);
      }
      return;
    }
    case WaveKind::regular:
      if (t.hs_m <= 0.0 || t.tp_s <= 0.0) return;
      add(2.0 * pi / t.tp_s, 0.5 * t.hs_m, regular_phase_, t.wave_direction_rad);
      return;
    case WaveKind::measured:
      for (const auto& h : settings_.measured) add(h.omega, h.amplitude, h.phase, t.wave_direction_rad);
      return;
  }
}

void Environment::build_gust(double mean_speed, std::vector<double>& out) const {
  for (std::size_t j = 0; j < out.size() && j < gust_frequency_hz_.size(); ++j) {
    const double s = gust_density(settings_.gust, gust_frequency_hz_[j], mean_speed, settings_.gust_height_m);
    out[j] = std::sqrt(2.0 * s * gust_bin_width_[j]);
  }
}

void Environment::start(double t, const EnvironmentTarget& target) {
  target_ = target;
  build_components(target, sets_[0]);
  sets_[1].clear();
  coherent_ = true;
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

void Environment::update(double t, const EnvironmentTarget& desired) {
  // Waves: start a ramp on a change, unless a wave ramp is running (the change then waits for its end).
  if (wave_ramp_active_ && !wave_ramp_active(t)) wave_ramp_active_ = false;
  if (!wave_ramp_active_ && !desired.same_waves(target_)) {
    origin_ = target_;
    std::swap(sets_[0], sets_[1]);  // the old target becomes the origin (no allocation)
    build_components(desired, sets_[0]);
    const auto& a = sets_[0];
    const auto& b = sets_[1];
    coherent_ = a.size() == b.size();
    for (std::size_t i = 0; coherent_ && i < a.size(); ++i) {
      coherent_ = a[i].omega == b[i].omega && a[i].phase == b[i].phase && a[i].direction == b[i].direction;
    }
    target_.kind = desired.kind;
    target_.hs_m = desired.hs_m;
    target_.tp_s = desired.tp_s;
    target_.wave_direction_rad = desired.wave_direction_rad;
    wave_ramp_start_ = t;
    ++generation_;
    wave_ramp_active_ = settings_.ramp_time_s > 0.0;
    if (!wave_ramp_active_) sets_[1].clear();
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

void Environment::rebuild_components() {
  build_components(target_, sets_[0]);
  if (wave_ramp_active_) {
    build_components(origin_, sets_[1]);
  } else {
    sets_[1].clear();
  }
  ++generation_;
}

void Environment::wave_weights(double t, double& w_target, double& w_origin) const {
  if (!wave_ramp_active(t)) {
    w_target = 1.0;
    w_origin = 0.0;
    return;
  }
  const double s = ramp_fraction(t, wave_ramp_start_);
  if (coherent_) {
    w_target = s;
    w_origin = 1.0 - s;
  } else {
    w_target = std::sin(0.5 * pi * s);
    w_origin = std::cos(0.5 * pi * s);
  }
}

namespace {

// The elevation of the two component sets blended with weights w0 (sets[0]) and w1 (sets[1]); cosine(set, i) is the
// cosine of component i's phase. Coherent sets share their phases, so only set 0's are read.
template <class Cosine>
double blended_elevation(const std::vector<WaveComponent> (&sets)[2], bool coherent, double w0, double w1,
                         Cosine&& cosine) {
  double eta = 0.0;
  const auto& a = sets[0];
  const auto& b = sets[1];
  if (w1 == 0.0 || coherent) {
    const bool blend = w1 != 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) {
      const double amp = blend ? w0 * a[i].amplitude + w1 * b[i].amplitude : a[i].amplitude;
      eta += amp * cosine(0, i);
    }
    return eta;
  }
  for (std::size_t i = 0; i < a.size(); ++i) eta += w0 * a[i].amplitude * cosine(0, i);
  for (std::size_t i = 0; i < b.size(); ++i) eta += w1 * b[i].amplitude * cosine(1, i);
  return eta;
}

}  // namespace

double Environment::elevation(double t, double north, double east) const {
  double w0, w1;
  wave_weights(t, w0, w1);
  return blended_elevation(sets_, coherent_, w0, w1, [&](int set, std::size_t i) {
    const WaveComponent& c = sets_[set][i];
    return std::cos(c.omega * t + c.k_north * north + c.k_east * east + c.phase);
  });
}

double Environment::elevation_from_phases(double t, const double* cos_set0, const double* cos_set1) const {
  double w0, w1;
  wave_weights(t, w0, w1);
  return blended_elevation(sets_, coherent_, w0, w1,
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
