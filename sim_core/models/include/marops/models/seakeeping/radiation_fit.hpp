#pragma once
// Frequency-domain identification of the radiation kernels (docs/models/hydro_database.md). For each DOF pair the
// data K(i w) = B(w) + i w (A(w) - A(inf)) is fitted by K(s) = P(s) / Q(s) with Q monic of order n, P of degree n - 1
// and P(0) = 0 (the kernel's zero at s = 0; relative degree 1 makes K(i w) -> 0 like 1/w). Least squares on
// Q K - P = 0 iterated with the weights 1 / |Q_previous| (Sanathanan-Koerner), in frequencies scaled by the highest
// one. When A(inf) is not known it is an extra unknown (the i w A(inf) term is fitted along with P/Q). Unstable poles
// are reflected into the left half-plane and the numerator refitted, so every model is stable by construction. The
// order is the smallest in [min_order, max_order] whose fit error meets target_error (and, for diagonal terms, that
// is passive on a dense grid); failing that, the passive order with the least error.
#include <optional>
#include <utility>

#include "marops/models/seakeeping/radiation_state_space.hpp"

namespace marops::models::seakeeping {

struct RadiationFitOptions {
  int min_order = 2;
  int max_order = 10;
  double target_error = 0.02;
  int iterations = 30;
  // A pair is fitted when max|B_ij| or max w |A_ij - A_ij(inf)| exceeds this fraction of sqrt(max|B_ii| max|B_jj|)
  // (respectively of the diagonal equivalents).
  double negligible_fraction = 0.01;
};

struct RadiationFitReport {
  RadiationKernel kernel;
  std::vector<std::pair<int, double>> error_by_order;  // (order, fit error) for every order tried
};

// One kernel from samples A(w), B(w) at increasing w > 0. Throws Error(model) for fewer samples than unknowns.
RadiationFitReport fit_radiation_kernel(const std::vector<double>& omega_rad_s, const std::vector<double>& added_mass,
                                        const std::vector<double>& damping, std::optional<double> added_mass_infinite,
                                        const RadiationFitOptions& options, bool diagonal = true);

// Every non-negligible pair of a database (A(inf) from the database where it has it, estimated otherwise).
RadiationModel fit_radiation_model(const HydroDatabase& db, const RadiationFitOptions& options);

// The impulse response from the damping alone, k(t) = (2 / pi) int_0^inf B(w) cos(w t) dw, by the trapezoid rule over
// the samples with B(0) = 0 added and nothing beyond the last sample (truncation).
double impulse_response_from_damping(const std::vector<double>& omega_rad_s, const std::vector<double>& damping,
                                     double t_s);

// min Re K(i w) over 400 log-spaced frequencies from w_min / 10 to 10 w_max.
double min_real_part(const RadiationStateSpace& model, double omega_min, double omega_max);

}  // namespace marops::models::seakeeping
