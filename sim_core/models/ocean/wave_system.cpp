#include "marops/models/ocean/wave_system.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "marops/core/error.hpp"
#include "marops/core/math/constants.hpp"
#include "marops/core/math/uniform.hpp"

namespace marops::models::ocean {

namespace {
using math::pi;

using math::uniform01;

// Integral of f over [lo, lo + 16 h] by Simpson's rule on 16 intervals.
template <class F>
double simpson16(F&& f, double lo, double h) {
  double sum = f(lo) + f(lo + 16.0 * h);
  for (int j = 1; j < 16; ++j) sum += (j % 2 ? 4.0 : 2.0) * f(lo + j * h);
  return sum * (h / 3.0);  // the rounding of the single-system code (bit-identical components)
}
}  // namespace

std::uint64_t WaveSystemGrid::system_seed(std::uint64_t seed, int index) {
  // splitmix64 of the seed offset by the index: a different, well-mixed seed per system.
  std::uint64_t z = seed + static_cast<std::uint64_t>(index) * 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

void WaveSystemGrid::configure(const WaveSystemSettings& settings, double omega_min, double omega_max,
                               std::mt19937_64& rng, const std::vector<WaveComponent>& measured) {
  if (settings.components < 1) throw_config("wave system: the number of components must be >= 1");
  settings_ = settings;
  omega_min_ = omega_min;
  omega_max_ = omega_max;
  measured_ = measured;
  const SpreadingSampler sampler(settings.spreading,
                                 settings.spreading == Spreading::cos_n ? settings.spreading_n : settings.spreading_s);
  const auto n = static_cast<std::size_t>(settings.components);
  const double width = (omega_max - omega_min) / static_cast<double>(n);
  u_frequency_.resize(n);
  equal_omega_.resize(n);
  phase_.resize(n);
  offset_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    // Three draws per component, always in this order, so that a spreading change does not move the phases.
    const double u_frequency = uniform01(rng), u_phase = uniform01(rng), u_direction = uniform01(rng);
    u_frequency_[i] = u_frequency;
    equal_omega_[i] = omega_min + (static_cast<double>(i) + u_frequency) * width;
    phase_[i] = 2.0 * pi * u_phase;
    offset_[i] = sampler.offset(u_direction);
  }
  regular_phase_ = 0.0;
  capacity_ = std::max<std::size_t>({n, measured.size(), 1});
  configure_directional_table(rng);
  edges_.assign(n + 1, 0.0);
  cumulative_.assign(static_cast<std::size_t>(energy_table_intervals) + 1, 0.0);
}

void WaveSystemGrid::configure_directional_table(std::mt19937_64& rng) {
  table_components_.clear();
  table_begin_.assign(1, 0);
  const DirectionalSpectrumTable* table = settings_.directional_table.get();
  if (table == nullptr) return;
  // Every window drawn now, in window order, from one generator seeded by a single draw of the system's stream: the
  // sea of a window does not depend on when in the run it comes into force, and the stepping never allocates.
  std::size_t cells = 0;
  for (std::size_t w = 0; w < table->windows.size(); ++w) {
    for (std::size_t i = 0; i < table->frequencies(); ++i) {
      for (std::size_t j = 0; j < table->directions(); ++j) cells += table->cell_energy(w, i, j) > 0.0 ? 1 : 0;
    }
  }
  const std::size_t total = cells * static_cast<std::size_t>(std::max(settings_.directional.components_per_cell, 1));
  if (total > max_directional_components) {
    throw_config("directional spectrum: " + table->source + ": " + std::to_string(total) +
                 " components over all windows; expected at most " + std::to_string(max_directional_components) +
                 " (fewer components per cell, cells or windows)");
  }
  std::mt19937_64 table_rng(rng());
  table_components_.reserve(total);
  for (std::size_t w = 0; w < table->windows.size(); ++w) {
    const auto window = discretise_directional_window(*table, w, settings_.directional, table_rng);
    table_components_.insert(table_components_.end(), window.begin(), window.end());
    table_begin_.push_back(table_components_.size());
    capacity_ = std::max(capacity_, window.size());
  }
}

int WaveSystemGrid::window_at(double t_s) const {
  const DirectionalSpectrumTable* table = settings_.directional_table.get();
  return table == nullptr ? 0 : static_cast<int>(table->window_at(t_s));
}

double WaveSystemGrid::table_scale(const WaveSystemTarget& t) const {
  const double m0 = settings_.custom_table.zeroth_moment();
  return t.hs_m > 0.0 && m0 > 0.0 ? t.hs_m * t.hs_m / 16.0 / m0 : 1.0;
}

double WaveSystemGrid::density(const WaveSystemTarget& t, double w) const { return density(t, w, table_scale(t)); }

double WaveSystemGrid::density(const WaveSystemTarget& t, double w, double scale) const {
  switch (t.kind) {
    case WaveKind::jonswap: return jonswap_density(w, t.hs_m, t.tp_s, settings_.gamma);
    case WaveKind::pierson_moskowitz: return pierson_moskowitz_density(w, t.hs_m, t.tp_s);
    case WaveKind::custom_table: return scale * settings_.custom_table.density_at(w);
    case WaveKind::torsethaugen: return torsethaugen_density(w, t.hs_m, t.tp_s);
    case WaveKind::calm:
    case WaveKind::regular:
    case WaveKind::measured:
    case WaveKind::directional_table: return 0.0;
  }
  return 0.0;
}

void WaveSystemGrid::bin_edges(const WaveSystemTarget& t, std::vector<double>& edges) const {
  const std::size_t n = u_frequency_.size();
  edges.resize(n + 1);
  const double width = (omega_max_ - omega_min_) / static_cast<double>(n);
  for (std::size_t i = 0; i <= n; ++i) edges[i] = omega_min_ + static_cast<double>(i) * width;
  if (settings_.discretisation != Discretisation::equal_energy) return;
  const double scale = table_scale(t);
  // The cumulative energy on a fine grid (Simpson on each fine interval), inverted at i/N of the total by linear
  // interpolation inside the fine interval that holds it.
  const auto m = static_cast<std::size_t>(energy_table_intervals);
  const double dw = (omega_max_ - omega_min_) / static_cast<double>(m);
  auto& c = cumulative_;
  c[0] = 0.0;
  double s_lo = density(t, omega_min_, scale);
  for (std::size_t j = 0; j < m; ++j) {
    const double lo = omega_min_ + static_cast<double>(j) * dw;
    const double s_hi = density(t, lo + dw, scale);
    c[j + 1] = c[j] + dw / 6.0 * (s_lo + 4.0 * density(t, lo + 0.5 * dw, scale) + s_hi);
    s_lo = s_hi;
  }
  const double total = c[m];
  if (!(total > 0.0)) return;  // no energy on the grid: equal widths
  std::size_t j = 0;
  for (std::size_t i = 1; i < n; ++i) {
    const double level = total * static_cast<double>(i) / static_cast<double>(n);
    while (j + 1 < m && c[j + 1] < level) ++j;
    const double span = c[j + 1] - c[j];
    const double f = span > 0.0 ? std::clamp((level - c[j]) / span, 0.0, 1.0) : 0.0;
    edges[i] = std::max(edges[i - 1], omega_min_ + (static_cast<double>(j) + f) * dw);
  }
  edges[n] = omega_max_;
}

void WaveSystemGrid::append_components(const WaveSystemTarget& t, double g, std::vector<WaveComponent>& out) const {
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
    case WaveKind::torsethaugen:
    case WaveKind::custom_table: {
      if (t.kind != WaveKind::custom_table && t.hs_m <= 0.0) return;
      const double scale = table_scale(t);
      const auto density_at = [&](double w) { return density(t, w, scale); };
      const std::size_t n = u_frequency_.size();
      if (settings_.discretisation == Discretisation::equal_energy) {
        bin_edges(t, edges_);  // sized at configure: no allocation
        for (std::size_t i = 0; i < n; ++i) {
          const double lo = edges_[i], hi = edges_[i + 1];
          const double energy = simpson16(density_at, lo, (hi - lo) / 16.0);
          add(lo + u_frequency_[i] * (hi - lo), std::sqrt(2.0 * energy), phase_[i], t.direction_rad + offset_[i]);
        }
        return;
      }
      const double width = (omega_max_ - omega_min_) / static_cast<double>(n);
      for (std::size_t i = 0; i < n; ++i) {
        // The component carries the energy of its whole bin (Simpson, 16 intervals), so that the variance of the
        // sea equals the integral of S over the grid whatever frequency was drawn inside the bin.
        const double lo = omega_min_ + static_cast<double>(i) * width;
        const double energy = simpson16(density_at, lo, width / 16.0);
        add(equal_omega_[i], std::sqrt(2.0 * energy), phase_[i], t.direction_rad + offset_[i]);
      }
      return;
    }
    case WaveKind::regular:
      if (t.hs_m <= 0.0 || t.tp_s <= 0.0) return;
      add(2.0 * pi / t.tp_s, 0.5 * t.hs_m, regular_phase_, t.direction_rad);
      return;
    case WaveKind::measured:
      for (const auto& h : measured_) add(h.omega, h.amplitude, h.phase, t.direction_rad);
      return;
    case WaveKind::directional_table: {
      // The table's own energy and directions: Hs, Tp and the mean direction of the target do not apply.
      if (table_begin_.size() < 2) return;
      const auto windows = table_begin_.size() - 1;
      const auto w = static_cast<std::size_t>(std::clamp<int>(t.window, 0, static_cast<int>(windows) - 1));
      for (std::size_t i = table_begin_[w]; i < table_begin_[w + 1]; ++i) {
        const DirectionalComponent& c = table_components_[i];
        add(c.omega_rad_s, c.amplitude_m, c.phase_rad, c.direction_from_rad);
      }
      return;
    }
  }
}

}  // namespace marops::models::ocean
