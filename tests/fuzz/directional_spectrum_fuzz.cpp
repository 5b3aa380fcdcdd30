// libFuzzer harness of the directional spectrum reader (marops/models/ocean/directional_spectrum.hpp) and of the
// discretisation of its first window. The input is the file's text. A refusal is an Error of category config; anything
// else escaping (a crash, a sanitizer report, another exception) is a finding, and so is a table that breaks the
// reader's promises: at least two frequencies and two directions, cells that tile the frequency axis and the circle,
// finite non-negative densities, increasing window starts, components whose variance is the window's.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <random>
#include <sstream>
#include <string>

#include "marops/core/error.hpp"
#include "marops/models/ocean/directional_components.hpp"
#include "marops/models/ocean/directional_spectrum.hpp"

namespace {

void require(bool condition, const char* what) {
  if (condition) return;
  std::cerr << "directional spectrum: broken promise: " << what << "\n";
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace ocean = marops::models::ocean;
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    const ocean::DirectionalSpectrumTable t = ocean::read_directional_spectrum(in, "fuzz.csv");
    const std::size_t nf = t.frequencies(), nd = t.directions();
    require(nf >= 2 && nd >= 2, "at least two frequencies and two directions");
    require(!t.windows.empty(), "at least one window");
    for (std::size_t i = 0; i < nf; ++i) {
      require(t.omega_low[i] >= 0.0 && t.omega_low[i] < t.omega_rad_s[i] && t.omega_rad_s[i] < t.omega_high[i],
              "frequency cells around their centres");
      require(i == 0 || t.omega_low[i] == t.omega_high[i - 1], "frequency cells tile the axis");
    }
    double circle = 0.0;
    for (std::size_t j = 0; j < nd; ++j) circle += t.direction_high[j] - t.direction_low[j];
    require(std::fabs(circle - 2.0 * 3.14159265358979323846) < 1e-9, "direction cells cover the circle");
    for (std::size_t w = 0; w < t.windows.size(); ++w) {
      require(t.windows[w].density.size() == nf * nd, "one density per cell");
      require(w == 0 || t.windows[w].start_s > t.windows[w - 1].start_s, "window starts increase");
      for (double d : t.windows[w].density) require(std::isfinite(d) && d >= 0.0, "finite densities >= 0");
      require(std::isfinite(t.variance(w)), "finite variance");
    }
    std::mt19937_64 rng(1);
    const auto components = ocean::discretise_directional_window(t, 0, {}, rng);
    double variance = 0.0;
    for (const auto& c : components) {
      require(std::isfinite(c.omega_rad_s) && std::isfinite(c.amplitude_m), "finite components");
      require(c.direction_from_rad >= 0.0 && c.direction_from_rad < 2.0 * 3.14159265358979323846,
              "directions in [0, 2 pi)");
      variance += 0.5 * c.amplitude_m * c.amplitude_m;
    }
    require(std::fabs(variance - t.variance(0)) <= 1e-9 * t.variance(0) + 1e-300, "component variance = table's");
  } catch (const marops::Error& e) {
    if (e.category() != marops::ErrorCategory::config) throw;
  }
  return 0;
}
