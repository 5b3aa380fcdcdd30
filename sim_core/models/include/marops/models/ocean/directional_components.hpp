#pragma once
// Discretisation of one window of a measured directional spectrum (directional_spectrum.hpp) into wave components:
// each cell (frequency i, direction j) with energy E_ij = E d_omega d_theta > 0 becomes components_per_cell
// components of amplitude sqrt(2 E_ij / components_per_cell), each with its own frequency drawn uniformly in the
// cell's frequency range (stratified: component k of K in the k-th of K equal sub-ranges), its own direction uniform
// in the cell's direction range and a phase uniform in [0, 2 pi). The variance of their sum, sum a^2 / 2, is the
// table's integral sum E_ij exactly; no frequency repeats, so neither does the sea. The draws come from the given
// std::mt19937_64, three per component (frequency, direction, phase) in cell order (frequency-major), uniforms from
// the top 53 bits (portable). A heading-relative table is turned to north by adding heading_rad to every direction.
// Free of the Environment: the caller gives the components a wavenumber (deep water k = omega^2 / g) and sums them.
#include <cstddef>
#include <random>
#include <vector>

#include "marops/models/ocean/directional_spectrum.hpp"

namespace marops::models::ocean {

struct DirectionalComponent {
  double omega_rad_s = 0.0;         // circular frequency
  double amplitude_m = 0.0;         // sqrt(2 E d_omega d_theta / components_per_cell)
  double direction_from_rad = 0.0;  // coming from, clockwise from north, in [0, 2 pi)
  double phase_rad = 0.0;           // uniform in [0, 2 pi), for a caller that has no phases of its own
};

struct DirectionalDiscretisation {
  int components_per_cell = 1;  // 1..64
  double heading_rad = 0.0;     // the ship's heading, for a heading-relative table (ignored for a north one)
};

// The components of window `window` (0-based) of the table. Throws Error(config) for a window out of range or
// components_per_cell outside 1..64.
std::vector<DirectionalComponent> discretise_directional_window(const DirectionalSpectrumTable& table,
                                                                std::size_t window,
                                                                const DirectionalDiscretisation& settings,
                                                                std::mt19937_64& rng);

}  // namespace marops::models::ocean
