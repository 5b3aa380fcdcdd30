#pragma once
// Frequency-domain rigid-body motions from a hydrodynamic database (docs/models/hydro_database.md):
//   [-w^2 (M + A(w)) + i w (B(w) + B_visc) + C] x = F(w, beta),
// x the complex motion amplitude per metre of wave amplitude (m/m, rad/m) about the database's reference point, in
// its body axes (x forward, y starboard, z down), e^{i w t} convention. In long waves heave tends to x3 = -1: the hull
// follows the surface, which rises (z down) when the elevation is positive.
#include <Eigen/Core>

#include "marops/models/seakeeping/hydro_database.hpp"

namespace marops::models::seakeeping {

// The 6x6 rigid-body mass matrix about a reference point (Fossen's M_RB): [m I, -m S(r); m S(r), I_g - m S(r)^2],
// with r the centre of gravity from the reference point in body axes and I_g the inertia tensor about the CG.
Matrix6d rigid_body_mass_matrix(double mass_kg, const Eigen::Vector3d& cg_from_reference_m,
                                const Eigen::Matrix3d& inertia_about_cg_kg_m2);

// One frequency: solves the 6x6 complex system; throws Error(model) when it is singular.
Vector6cd solve_motion(double omega_rad_s, const Matrix6d& mass, const Matrix6d& added_mass, const Matrix6d& damping,
                       const Matrix6d& restoring, const Vector6cd& force);

// Every frequency and heading of the database: indexed like HydroDatabase::excitation.
std::vector<Vector6cd> motion_raos(const HydroDatabase& db, const Matrix6d& mass, const Matrix6d& viscous_damping);

}  // namespace marops::models::seakeeping
