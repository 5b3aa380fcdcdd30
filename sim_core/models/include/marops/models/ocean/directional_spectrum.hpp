#pragma once
// A measured directional wave spectrum E(f, theta) in time windows (a wave radar's output, one window per minute),
// read from a CSV file by the simulator's numeric-table rules (marops/core/numeric_table.hpp). The file format is
// documented in docs/models/ocean.md, "Measured directional spectra (file format)":
//
//   start_s, frequency_hz, from_north_0, from_north_10, ..., from_north_350      (or from_heading_<deg>)
//   0,       0.04,         0.0012,       ...
//
// one row per window and frequency, directions "coming from" in degrees in the header, the density in m^2 / (Hz deg),
// -999.99 for a missing value. Ranges: 0 < f <= 10 Hz, 0 <= direction < 360 deg, 0 <= E <= 1e6 m^2/(Hz deg). Inside, everything is SI: circular frequency (rad/s), direction (rad), density over
// (omega, theta) in m^2 s / rad^2, so that a cell's energy is E(omega, theta) d_omega d_theta (m^2).
// Nothing here knows the Environment: discretise a window with directional_components.hpp.
#include <cstddef>
#include <istream>
#include <string>
#include <vector>

namespace marops::models::ocean {

// What the directions of the table are measured from: clockwise from north, or clockwise from the bow (the ship's
// heading; 0 = coming from ahead, 90 deg = from starboard).
enum class DirectionReference : int { north = 0, heading = 1 };

// The value that marks a missing cell in the file.
inline constexpr double directional_missing_value = -999.99;

struct DirectionalSpectrumWindow {
  double start_s = 0.0;          // start of the window (s, the file's time axis)
  std::vector<double> density;   // [frequency * directions + direction], m^2 s / rad^2
  std::size_t missing_cells = 0; // cells that were -999.99 in the file (taken as 0)
  int first_line = 0;            // file line of the window's first row
};

struct DirectionalSpectrumTable {
  std::string source;  // the file the table came from
  DirectionReference reference = DirectionReference::north;
  // Frequency cells (rad/s): centres as in the file, bounds half-way to the neighbours, the end cells extended by
  // half their neighbour's spacing (never below 0).
  std::vector<double> omega_rad_s, omega_low, omega_high;
  // Direction cells (rad, coming from, clockwise from reference): centres as in the file, bounds half-way to the
  // neighbours around the circle (the table covers 2 pi; a bound may lie below 0 or above 2 pi).
  std::vector<double> direction_rad, direction_low, direction_high;
  std::vector<DirectionalSpectrumWindow> windows;

  std::size_t frequencies() const { return omega_rad_s.size(); }
  std::size_t directions() const { return direction_rad.size(); }
  double density(std::size_t window, std::size_t frequency, std::size_t direction) const {
    return windows[window].density[frequency * directions() + direction];
  }
  // Energy of a cell, E d_omega d_theta (m^2).
  double cell_energy(std::size_t window, std::size_t frequency, std::size_t direction) const;
  // The window's variance: the sum of its cells' energies (m^2); Hs = 4 sqrt(variance).
  double variance(std::size_t window) const;
  // The window's mean direction (coming from, rad in [0, 2 pi), clockwise from north):
  // atan2(sum E sin(theta) d_omega d_theta, sum E cos(theta) d_omega d_theta) over the cell centres, heading_rad
  // added for a heading-relative table (ignored for a north-referenced one).
  double mean_direction_rad(std::size_t window, double heading_rad) const;
  // The index of the window in force at time t: the last window starting at or before t (the first before it).
  std::size_t window_at(double t_s) const;
};

// Reads a directional spectrum file. Throws Error(io) when it cannot be opened and Error(config) naming the file, the
// line, the column (its number and header name), the value found and what was expected for anything malformed.
DirectionalSpectrumTable read_directional_spectrum(const std::string& path);
// The same from a stream; source names it in messages.
DirectionalSpectrumTable read_directional_spectrum(std::istream& in, const std::string& source);

}  // namespace marops::models::ocean
