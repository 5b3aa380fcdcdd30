#pragma once
// Wave spectra and directional spreading (docs/models/ocean.md). Frequencies are circular (rad/s), densities in
// m^2 s / rad, so that the variance of the elevation is the integral of S over omega (= Hs^2 / 16).
#include <string>
#include <vector>

namespace marops::models::ocean {

// Pierson-Moskowitz in the DNV-RP-C205 (3.5.5) form from Hs (m) and Tp (s).
double pierson_moskowitz_density(double omega_rad_s, double hs_m, double tp_s);
// JONSWAP in the DNV-RP-C205 form: (1 - 0.287 ln gamma) S_PM gamma^exp(-(w - wp)^2 / (2 sigma^2 wp^2)),
// sigma = 0.07 for w <= wp, 0.09 above. gamma = 1 gives Pierson-Moskowitz.
double jonswap_density(double omega_rad_s, double hs_m, double tp_s, double gamma);
// Torsethaugen two-peak spectrum (wind sea + swell) in the simplified form of Torsethaugen & Haver (2004) as given in
// DNV-RP-C205 (2010) 3.5.7: two generalized-JONSWAP systems (N = M = 4) whose heights, periods and primary gamma
// follow from Hs and Tp; Tp <= Tf = 6.6 Hs^(1/3) is wind-dominated, above swell-dominated. The variance is within
// 3.5 % of Hs^2/16 for Hs 1..12 m, Tp 2 sqrt(Hs)..25 s (A_gamma is DNV's fit; docs/models/ocean.md "Torsethaugen").
double torsethaugen_density(double omega_rad_s, double hs_m, double tp_s);

// Deep-water dispersion: k = omega^2 / g.
inline double deep_water_wavenumber(double omega_rad_s, double gravity) { return omega_rad_s * omega_rad_s / gravity; }

// Encounter frequency for a craft at speed U (m/s) and relative wave propagation angle beta (rad; 0 following sea,
// pi head sea): w_e = w - w^2 U cos(beta) / g.
double encounter_frequency(double omega_rad_s, double speed_m_s, double beta_rad, double gravity);

// A tabulated spectrum (custom CSV): rows "omega_rad_s, density_m2s_per_rad", omega strictly increasing.
struct SpectrumTable {
  std::vector<double> omega;
  std::vector<double> density;
  // Linear interpolation; 0 outside the table.
  double density_at(double omega_rad_s) const;
  // Trapezoidal zeroth moment (m^2).
  double zeroth_moment() const;
  bool empty() const { return omega.empty(); }
};

// Reads a table of frequency (rad/s) and density (m^2 s/rad) by the rules of marops/core/numeric_table.hpp (comments,
// an optional header, CRLF); frequencies must increase, values be >= 0. Throws Error(io) when unreadable,
// Error(config) naming the file, line and column for a malformed table.
SpectrumTable load_spectrum_table(const std::string& path);

// Reads a numeric table of at least two columns and two rows (marops/core/numeric_table.hpp) and returns its first two
// columns; `what` leads the error messages. Used for the spectrum table and the measured wave record.
std::vector<std::pair<double, double>> read_two_column_csv(const std::string& path, const std::string& what);

// Directional spreading, angle offsets from the mean direction in [-pi/2, pi/2] (cos^2, cos^n) or [-pi, pi] (cos-2s).
enum class Spreading : int { long_crested = 0, cos_squared = 1, cos_2s = 2, cos_n = 3 };
// Density D(theta) of the spreading (integrates to 1 over its support). The parameter s is the exponent s of cos-2s,
// D = Gamma(s+1) / (2 sqrt(pi) Gamma(s+1/2)) cos^{2s}(theta/2), or the exponent n of cos^n,
// D = Gamma(n/2+1) / (sqrt(pi) Gamma(n/2+1/2)) cos^n(theta) on |theta| <= pi/2 (DNV-RP-C205 3.5.8.4); unused otherwise.
double spreading_density(Spreading kind, double theta_rad, double s);
// The first circular moment r1 = int D(theta) cos(theta) dtheta of a spreading: s/(s+1) for cos-2s,
// Gamma(n/2+1)^2 / (Gamma(n/2+1/2) Gamma(n/2+3/2)) for cos^n (8/(3 pi) for cos^2), 1 long-crested.
double spreading_first_moment(Spreading kind, double s);
// Inverse cumulative distribution: the offset whose CDF is u in [0, 1), tabulated and inverted numerically.
class SpreadingSampler {
 public:
  SpreadingSampler(Spreading kind, double s, int table_size = 2048);
  double offset(double u) const;

 private:
  Spreading kind_;
  std::vector<double> theta_, cdf_;
};

}  // namespace marops::models::ocean
