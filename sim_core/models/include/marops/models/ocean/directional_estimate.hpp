#pragma once
// Directional estimators (verification of a simulated wave field, docs/models/ocean.md "Directional estimators"):
// from the elevation eta and its two slopes d eta / d north, d eta / d east at one point (a heave-pitch-roll buoy, or
// a small cross of five gauges by central differences), the first four Fourier coefficients of the directional
// distribution at each frequency (Longuet-Higgins, Cartwright & Smith 1963), with the simulator's convention (coming
// from, clockwise from north):
//   a1 = Q_{eta,n} / sqrt(C_eta (C_nn + C_ee)),  b1 = Q_{eta,e} / sqrt(C_eta (C_nn + C_ee)),
//   a2 = (C_nn - C_ee) / (C_nn + C_ee),          b2 = 2 C_ne / (C_nn + C_ee),
// where C are co-spectra and Q quadrature spectra (Welch: Hann-windowed segments, half overlapping). For a component
// a cos(w t + k (n cos chi + e sin chi) + eps) they are a1 = cos chi, b1 = sin chi, a2 = cos 2 chi, b2 = sin 2 chi,
// so a1 = int D cos, b1 = int D sin, a2 = int D cos 2, b2 = int D sin 2. The mean direction theta1 = atan2(b1, a1),
// r1 = sqrt(a1^2 + b1^2) and the circular spread sigma1 = sqrt(2 (1 - r1)) (Kuik, van Vledder & Holthuijsen 1988);
// the Maximum Entropy estimate of D from (a1, b1, a2, b2) (Lygre & Krogstad 1986).
#include <cstddef>
#include <vector>

namespace marops::models::ocean {

struct DirectionalMoments {
  std::vector<double> omega_rad_s;  // bin centres
  double bin_width_rad_s = 0.0;
  std::vector<double> density;      // elevation spectrum S(omega) (m^2 s/rad), variance = sum density * bin_width
  std::vector<double> a1, b1, a2, b2;  // per bin (0 where the bin holds no slope energy)
};

// Estimates from three equally sampled series of the same length (dt in s): elevation (m), slope towards north and
// towards east (d eta / d n, d eta / d e, rad). segment_length samples per Welch segment (>= 16, <= the series
// length); segments overlap by half. Uses marops/core/math/dft.hpp. Throws Error(config) for inconsistent input.
DirectionalMoments estimate_directional_moments(const std::vector<double>& elevation,
                                                const std::vector<double>& slope_north,
                                                const std::vector<double>& slope_east, double dt_s,
                                                std::size_t segment_length);

struct DirectionalSummary {
  double variance_m2 = 0.0;  // sum of the density over the band times the bin width
  double a1 = 0.0, b1 = 0.0, a2 = 0.0, b2 = 0.0;  // energy-weighted means over the band
  double theta1_rad = 0.0;   // mean direction, coming from, clockwise from north, in [0, 2 pi)
  double r1 = 0.0;           // sqrt(a1^2 + b1^2)
  double sigma1_rad = 0.0;   // sqrt(2 (1 - r1))
};

// Energy-weighted band means over [omega_min, omega_max] (rad/s): a1 = sum S a1(w) / sum S, and so on.
DirectionalSummary summarise_directional_moments(const DirectionalMoments& moments, double omega_min,
                                                 double omega_max);

// The Maximum Entropy directional distribution (1/rad) at direction theta (coming from) for the coefficients
// (a1, b1, a2, b2) (Lygre & Krogstad 1986): with c1 = a1 + i b1, c2 = a2 + i b2,
//   phi1 = (c1 - c2 conj c1) / (1 - |c1|^2), phi2 = c2 - c1 phi1,
//   D(theta) = (1 - phi1 conj c1 - phi2 conj c2) / (2 pi |1 - phi1 e^{-i theta} - phi2 e^{-2 i theta}|^2).
double maximum_entropy_density(double a1, double b1, double a2, double b2, double theta_rad);

}  // namespace marops::models::ocean
