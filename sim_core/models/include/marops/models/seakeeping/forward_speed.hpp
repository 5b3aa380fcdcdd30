#pragma once
// Forward-speed radiation terms of strip theory (Salvesen, Tuck & Faltinsen 1970; docs/models/hydrodynamics.md,
// "Forward speed", which derives them in our axes) and the encounter frequency.
//
// A hull moving at U along +x (body axes x forward, y starboard, z down, or WAMIT's x forward, y port, z up: the
// formulas are the same in both) oscillating at the encounter frequency w_e has, without transom terms,
//   A(U) = A0 - (U / w_e^2) (B0 E - E^T B0) + (U^2 / w_e^2) E^T A0 E,
//   B(U) = B0 + U (A0 E - E^T A0) + (U^2 / w_e^2) E^T B0 E,
// with A0, B0 the zero-speed sums of the sectional coefficients at w_e and E the 6x6 matrix with E(heave, pitch) = 1,
// E(sway, yaw) = -1 (the steady stream past a pitched or yawed hull: a pitch angle theta gives the heave normal
// velocity U theta, a yaw angle psi the sway normal velocity -U psi). E maps rotations to translations only, so it
// is the same about every reference point. Element by element: A35 = A0_35 - U/w^2 B0_33, A53 = A0_53 + U/w^2 B0_33,
// B35 = B0_35 + U A0_33, B53 = B0_53 - U A0_33, A55 = A0_55 + U^2/w^2 A0_33, B55 = B0_55 + U^2/w^2 B0_33, and
// A26 = A0_26 + U/w^2 B0_22, A62 = A0_62 - U/w^2 B0_22, B26 = B0_26 - U A0_22, B62 = B0_62 + U A0_22,
// A66 = A0_66 + U^2/w^2 A0_22, B66 = B0_66 + U^2/w^2 B0_22, A46 = A0_46 + U/w^2 B0_42, A64 = A0_64 - U/w^2 B0_24,
// B46 = B0_46 - U A0_42, B64 = B0_64 + U A0_24 (and the same with the surge row and column, which strip theory
// leaves zero). For symmetric A0, B0 they satisfy the Timman-Newman relations A(U) = A(-U)^T, B(U) = B(-U)^T.
#include "marops/models/seakeeping/hydro_database.hpp"

namespace marops::models::seakeeping {

// The matrix E above.
Matrix6d forward_speed_coupling();

struct RadiationCoefficients {
  Matrix6d added_mass = Matrix6d::Zero();
  Matrix6d damping = Matrix6d::Zero();
};

// A(U), B(U) from A0, B0 at the encounter frequency omega_e (rad/s, != 0; its sign does not matter). U = 0 returns
// A0 and B0 unchanged, bit for bit. Throws Error(usage) for omega_e = 0 or a non-finite speed.
RadiationCoefficients with_forward_speed(const Matrix6d& added_mass_zero_speed, const Matrix6d& damping_zero_speed,
                                         double speed_m_s, double omega_e_rad_s);

// The encounter frequency of a deep-water wave of frequency omega for a hull moving at U along +x, heading as the
// database's (propagation direction clockwise from the bow: 0 following, pi head seas):
//   omega_e = omega - k U cos(heading),  k = omega^2 / g.
// Head seas raise it, following seas lower it (to zero and below when the hull overtakes the waves).
double encounter_frequency(double omega_rad_s, double heading_rad, double speed_m_s, double gravity_m_s2);

}  // namespace marops::models::seakeeping
