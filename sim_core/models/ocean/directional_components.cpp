#include "marops/models/ocean/directional_components.hpp"

#include <cmath>
#include <string>

#include "marops/core/error.hpp"
#include "marops/core/math/constants.hpp"
#include "marops/core/math/uniform.hpp"

namespace marops::models::ocean {

using math::pi;

namespace {
using math::uniform01;
}  // namespace

std::vector<DirectionalComponent> discretise_directional_window(const DirectionalSpectrumTable& table,
                                                                std::size_t window,
                                                                const DirectionalDiscretisation& settings,
                                                                std::mt19937_64& rng) {
  if (window >= table.windows.size()) {
    throw_config("directional spectrum: " + table.source + ": window " + std::to_string(window + 1) +
                 " requested, the file has " + std::to_string(table.windows.size()));
  }
  const int per_cell = settings.components_per_cell;
  if (per_cell < 1 || per_cell > 64) {
    throw_config("directional spectrum: components per cell " + std::to_string(per_cell) + ": expected 1..64");
  }
  const double turn = table.reference == DirectionReference::heading ? settings.heading_rad : 0.0;
  std::vector<DirectionalComponent> out;
  for (std::size_t i = 0; i < table.frequencies(); ++i) {
    const double w_lo = table.omega_low[i], w_span = table.omega_high[i] - table.omega_low[i];
    for (std::size_t j = 0; j < table.directions(); ++j) {
      const double energy = table.cell_energy(window, i, j);
      if (!(energy > 0.0)) continue;
      const double amplitude = std::sqrt(2.0 * energy / per_cell);
      const double d_lo = table.direction_low[j], d_span = table.direction_high[j] - table.direction_low[j];
      for (int k = 0; k < per_cell; ++k) {
        const double u_frequency = uniform01(rng), u_direction = uniform01(rng), u_phase = uniform01(rng);
        DirectionalComponent c;
        c.omega_rad_s = w_lo + w_span * (k + u_frequency) / per_cell;
        c.amplitude_m = amplitude;
        double chi = std::fmod(d_lo + d_span * u_direction + turn, 2.0 * pi);
        if (chi < 0.0) chi += 2.0 * pi;
        c.direction_from_rad = chi;
        c.phase_rad = 2.0 * pi * u_phase;
        out.push_back(c);
      }
    }
  }
  return out;
}

}  // namespace marops::models::ocean
