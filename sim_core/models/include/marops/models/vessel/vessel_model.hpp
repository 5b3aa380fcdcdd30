#pragma once
// VesselModel: Fossen's unified 6-DOF vessel model (Fossen 2011, Handbook of Marine Craft Hydrodynamics and Motion
// Control, ch. 6-10) for R/V Gunnerus after the 2019 lengthening by default. Equations: docs/models/vessel.md.
//
//   eta_dot = J(eta) nu
//   (M_RB + M_A) nu_dot = tau_ext + tau_wave1 + tau_drift + tau_wind - C_RB(nu) nu - C_A(nu_r) nu_r - D(nu_r) nu_r
//                         - g(eta) + M_A nu_c_dot,            nu_r = nu - nu_c (current)
// with the Coriolis terms of the horizontal-plane motion (u, v, r) only (unified manoeuvring-seakeeping model) and
// wave, wind and hydrostatic forces in the heading-aligned level frame (linear seakeeping; see the doc).
//
// Frames and conventions (used by the other components):
//  - Body frame (Fossen): x forward, y starboard, z down; body origin at the centre of gravity (CG).
//  - NED earth frame: north, east, down. Euler angles roll, pitch, yaw (zyx), yaw = heading clockwise from north.
//  - Points of attack are given relative to the aft perpendicular (AP) and the baseline (BL):
//      xpos forward from AP, ypos to starboard from the centreline, zpos UP from the baseline (m).
//    The lever from the CG is r = (xpos - lcg_rel_ap, ypos - tcg_rel_cl, -(zpos - vcg_rel_bl)) in body axes.
//  - Waves, wind and current directions are all "coming from", clockwise from north, in radians
//    (0: from the north, pi/2: from the east).
//
// Variables (names mirror the public Gunnerus VesselFmu, see shared/design/gunnerus-interfaces.md):
//  inputs
//   additionalBodyForce[i].force.{surge,sway,heave}                   N, body axes, i = 0..3 (thrusters use 0, 1, 2)
//   additionalBodyForce[i].pointOfAttackRel2APAndBL.{xpos,ypos,zpos}  m
//   additionalNedForce[j].force.{north,east,down}                     N, NED axes, j = 0..1 (crane structure, payload)
//   additionalNedForce[j].pointOfAttackRel2APAndBL.{xpos,ypos,zpos}   m (a point fixed in the ship, rel. AP/BL)
//     (a NED force is turned into ship axes by the heading only, consistent with the linear restoring)
//   wave_height (m: Hs, or crest-to-trough height of a regular wave), peak_period (s: Tp, or the regular period),
//   wave_direction (rad, coming from), wave_spectrum (integer: 0 calm, 1 JONSWAP, 2 Pierson-Moskowitz, 3 regular,
//   4 custom table from spectrum_file, 5 measured series from wave_series_file, 6 Torsethaugen, 7 measured
//   directional spectrum from directional_spectrum_file), global_cur_vel (m/s),
//   global_cur_dir (rad, coming from), input_global_wind_vel (m/s, mean at 10 m), input_global_wind_dir (rad, from).
//   wave2_height, wave2_peak_period, wave2_direction, wave2_spectrum (the same, without 5 and 7) and wave3_*: further
//   wave systems (docs/models/ocean.md "Wave systems"); Hs 0 or spectrum 0 = that system is off.
//   The environment inputs may change during a run; the model ramps to the new values over environment_ramp_time.
//  parameters (defaults: Gunnerus after 2019; scenarios/parameters/gunnerus_vessel.json)
//   initial_{north,east,down}_position (m), initial_heading, initial_roll, initial_pitch (rad),
//   initial_surge_velocity (m/s),
//   mass (kg), radius_of_gyration_{roll,pitch,yaw} (m), added_mass_{surge,sway,heave,roll,pitch,yaw} (kg, kg m^2),
//   linear_damping_{surge,sway,heave,roll,pitch,yaw} (N s/m, N m s/rad), damping_ratio_{heave,roll,pitch} (-, extra
//   linear damping as a fraction of critical), quadratic_damping_{surge,sway,roll,yaw} (kg/m, kg m^2/rad^2),
//   water_density, air_density (kg/m^3), gravity (m/s^2), displaced_volume (m^3), waterplane_area (m^2),
//   metacentric_height_transverse, metacentric_height_longitudinal (m), restoring_heave_pitch (N/rad),
//   length_between_perpendiculars, length_overall, beam, draught (m), lcg_rel_ap, tcg_rel_cl, vcg_rel_bl (m),
//   wind: frontal_projected_area, lateral_projected_area (m^2), wind_lateral_centre_x (m, fwd of midship),
//   wind_lateral_centre_height (m above waterline), wind_cd_transverse, wind_cd_longitudinal_head,
//   wind_cd_longitudinal_stern, wind_delta, wind_kappa (Blendermann), wind_gust_spectrum (0 none, 1 Harris,
//   2 NORSOK), wind_gust_components,
//   waves: wave_components, wave_min_frequency, wave_max_frequency (rad/s), jonswap_gamma, wave_spreading (0 long-
//   crested, 1 cos^2, 2 cos-2s, 3 cos^n), wave_spreading_s, wave_spreading_n, wave_discretisation (0 equal-frequency,
//   1 equal-energy bins), spectrum_file, wave_series_file, directional_spectrum_file (CSV in time windows),
//   directional_components_per_cell, directional_table_heading (rad), rao_file (CSV, relative to the
//   scenario file; "" = the built-in box-hull table), wave_force_scale, wave_drift_scale, environment_ramp_time (s),
//   wave2_components, wave2_jonswap_gamma, wave2_spreading, wave2_spreading_s, wave2_spreading_n,
//   wave2_discretisation, wave2_spectrum_file and wave3_*: the same for the further systems,
//   hydro_database (own-format database file, relative to the scenario file; "" = the manoeuvring model above with
//   rao_file). With a database the seakeeping part is Cummins' equation about the CG instead:
//     (M_RB + A(inf)) nu_dot + mu + C eta = tau (the same manoeuvring, damping, wind and current terms),
//   A(inf), the fluid memory mu (fitted state-space models appended to the state), C and the wave excitation and mean
//   drift from the database; added_mass_* then only fill the diagonal entries the database leaves at zero (surge).
//  outputs
//   cg_x_rel_ap, cg_y_rel_cl, cg_z_rel_bl (m)
//   cgShipMotion.ned.{north,east,down} (m), cgShipMotion.angularDisplacement.{roll,pitch,yaw} (rad)
//   cgShipMotion.linearVelocity.{surge,sway,heave} (m/s), cgShipMotion.angularVelocity.{roll,pitch,yaw} (rad/s)
//   cgShipMotion.linearAcceleration.{surge,sway,heave} (m/s^2), cgShipMotion.angularAcceleration.{roll,pitch,yaw}
//   cgShipMotion.nedVelocity.{north,east,down} (m/s), wave_elevation (m, at the CG's horizontal position)
//   waveForce.{surge,sway,heave,roll,pitch,yaw}, windForce.{...}, externalForce.{...} (N, N m; body axes at the CG;
//   waveForce includes the mean drift)
//  Accelerations are computed from the inputs held during the last step (no direct feedthrough declared).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "marops/core/continuous_component.hpp"
#include "marops/core/math/constants.hpp"
#include "marops/models/seakeeping/hydro_database.hpp"
#include "marops/models/seakeeping/radiation_state_space.hpp"
#include "marops/models/ocean/environment.hpp"
#include "marops/models/ocean/wave_phasors.hpp"
#include "marops/models/vessel/force_rao.hpp"
#include "marops/models/gunnerus_defaults.hpp"

namespace marops::models {

class VesselModel : public ContinuousComponent {
 public:
  VesselModel();

  // For tests and benchmarks: the right-hand side at (t, x), x = [N, E, D, roll, pitch, yaw, u, v, w, p, q, r].
  void evaluate_derivatives(double t, const double* x, double* xdot) { derivatives(t, x, xdot); }
  // The total (rigid-body + added) mass matrix diagonal and the restoring coefficients used (valid after initialize).
  const std::array<double, 6>& total_mass_diagonal() const { return mass_total_; }
  double restoring(int dof) const { return restoring_[dof]; }
  double linear_damping_total(int dof) const { return damping_linear_total_[dof]; }
  const ForceRaoTable& force_rao() const { return rao_; }
  const ocean::Environment& environment() const { return environment_; }
  // With hydro_database (valid after initialize): the database as the model uses it (about the CG, headings over
  // [0, 2 pi), the zero diagonal added masses filled from added_mass_*), the rigid-body mass matrix at the CG, the
  // fitted fluid memory, and the viscous damping matrix of the frequency domain: the linear damping plus the
  // quadratic roll term linearised at a roll amplitude (8 / (3 pi)) w phi_a B44q.
  bool uses_hydro_database() const { return use_database_; }
  const seakeeping::HydroDatabase& hydro_database() const { return database_; }
  seakeeping::Matrix6d rigid_body_mass() const;
  const seakeeping::RadiationModel& fluid_memory() const { return memory_model_; }
  seakeeping::Matrix6d viscous_damping(double omega_rad_s, double roll_amplitude_rad) const;

  static constexpr int body_force_count = 4;
  static constexpr int ned_force_count = 2;

 protected:
  std::size_t state_size() const override { return 12 + memory_state_count_; }
  void initial_state(double* x) override;
  void derivatives(double t, const double* x, double* xdot) override;
  void update_outputs(double t, const double* x) override;
  void before_step(time_ns t, time_ns dt) override;
  void initialize_model() override;
  void on_restore() override;

 private:
  struct PointForce {
    double force[3] = {0, 0, 0};
    double point[3] = {0, 0, 0};  // xpos, ypos, zpos rel. AP / BL
  };
  // Sum of the forces that do not depend on the state (external point forces); computed once per macro step.
  void compute_external(const double* eta);
  void compute_wind(double t, const double* x, double* tau) const;
  void compute_waves(double t, const double* x, double* tau) const;  // after anchor_wave_phases in this step
  void anchor_wave_phases(double t, double t_end, const double* x);  // for evaluations in [t, t_end]
  void refresh_wave_coefficients(double t, double heading_rad);
  void rebuild_wave_coefficients(double heading_rad);
  void load_hydro_database(const std::string& path);  // sets the members of the database mode below
  // Cummins' equation: restoring C eta, the memory states' derivatives and nu_dot = (M_RB + A(inf))^-1 rhs.
  void restoring_from_database(const double* x, double* restoring) const;
  void cummins_accelerations(const double* x, const double* nu_r, const double* rhs_without_memory,
                             const double* current_rate, double* xdot) const;
  double mean_drift_of(double omega, double beta, int dof) const;
  ocean::EnvironmentTarget environment_target() const;
  void resolve_environment_ranges();      // the environment inputs' declared ranges, looked up once at initialize
  void check_environment_inputs() const;  // throws Error(model) naming the input
  static int ratio_dof_index(int k) { return k + 2; }  // damping_ratio_ = heave, roll, pitch

  // ---- parameters ----
  double initial_north_ = 0, initial_east_ = 0, initial_down_ = 0;
  double initial_heading_ = 0, initial_roll_ = 0, initial_pitch_ = 0, initial_surge_velocity_ = 0;
  double mass_kg_ = gunnerus_defaults::mass_kg;
  double radius_gyration_[3] = {3.0, 8.475, 8.475};
  std::array<double, 6> added_mass_ = gunnerus_defaults::added_mass;
  std::array<double, 6> linear_damping_ = gunnerus_defaults::linear_damping;
  double damping_ratio_[3] = {0.2, 0.0, 0.2};  // heave, roll, pitch
  double quadratic_damping_[4] = {6.8e3, 4.84e4, 0.0, 5.9e7};  // surge, sway, roll, yaw
  // The hull particulars (Lpp, beam, draught, volume, waterplane area, CG), water density and gravity: parameters bound
  // to the fields of the box hull that also gives the default Froude-Krylov forces (force_rao.hpp has the defaults).
  BoxHull hull_;
  double air_density_ = 1.224;
  double gm_transverse_ = 2.304, gm_longitudinal_ = 39.015, restoring_heave_pitch_ = 4.217e6;
  double loa_ = 36.25;
  double tcg_rel_cl_ = gunnerus_defaults::cg_m[1];
  double frontal_area_ = 115.2, lateral_area_ = 375.0, wind_centre_x_ = 0.0, wind_centre_height_ = 3.0;
  double wind_cd_transverse_ = 0.85, wind_cd_head_ = 0.55, wind_cd_stern_ = 0.65, wind_delta_ = 0.60,
         wind_kappa_ = 1.4;
  std::int64_t wind_gust_spectrum_ = 0, wind_gust_components_ = 50;
  // Per wave system (0: the wave_* variables, k: wave<k+1>_*): the kind is an input, the rest parameters.
  struct WaveSystemVariables {
    std::int64_t spectrum = 0;  // input (WaveKind)
    std::int64_t components = 100, spreading = 0, discretisation = 0;
    double gamma = 3.3, spreading_s = 10.0, spreading_n = 4.0;
    std::string spectrum_file;
  };
  WaveSystemVariables wave_systems_[ocean::max_wave_systems];
  double wave_min_frequency_ = 0.2, wave_max_frequency_ = 3.0;
  std::string wave_series_file_, rao_file_;
  std::string directional_spectrum_file_;  // wave_spectrum 7
  std::int64_t directional_components_per_cell_ = 1;
  double directional_table_heading_ = 0.0;
  double wave_force_scale_ = 1.0, wave_drift_scale_ = 1.0, environment_ramp_time_ = 10.0;
  std::string hydro_database_file_;

  // ---- inputs ----
  PointForce body_force_[body_force_count];
  PointForce ned_force_[ned_force_count];
  ocean::EnvironmentTarget environment_input_;  // the environment inputs but the wave kinds (wave_systems_[k].spectrum)
  static constexpr std::size_t environment_input_count = 4 + 4 * ocean::max_wave_systems;
  // their descriptions (resolve_environment_ranges)
  std::array<const VariableDescription*, environment_input_count> environment_ranges_{};

  // ---- outputs ----
  double cg_x_rel_ap_ = 0, cg_y_rel_cl_ = 0, cg_z_rel_bl_ = 0;
  double ned_[3] = {0, 0, 0}, angles_[3] = {0, 0, 0};
  double linear_velocity_[3] = {0, 0, 0}, angular_velocity_[3] = {0, 0, 0};
  double linear_acceleration_[3] = {0, 0, 0}, angular_acceleration_[3] = {0, 0, 0};
  double ned_velocity_[3] = {0, 0, 0};
  double wave_elevation_ = 0;
  double wave_force_out_[6] = {0}, wind_force_out_[6] = {0}, external_force_out_[6] = {0};

  // ---- derived (initialize) and per-step scratch ----
  std::array<double, 6> mass_total_{};
  double inertia_[3] = {0, 0, 0};
  double restoring_[6] = {0};
  double damping_linear_total_[6] = {0};
  double quadratic_roll_total_ = 0.0;  // quadratic_damping_roll plus the database's viscous roll damping
  double external_body_[6] = {0};  // external forces of this macro step, body axes at the CG
  ForceRaoTable rao_;
  ocean::Environment environment_;
  // Per wave component and set (0: ramp target, 1: ramp origin): force coefficients (re, im) for 6 DOF at
  // coefficient_heading_, per unit amplitude (times wave_force_scale), then their first and second derivatives with
  // respect to the heading: the right-hand side evaluates them at its own heading psi as c + d dc/dpsi + d^2/2
  // d2c/dpsi2, d = psi - coefficient_heading_, so the wave load is continuous in time across a refresh
  // (docs/models/vessel.md, "First-order wave forces").
  static constexpr std::size_t coefficient_stride = 36;  // [re, im] x 6 DOF, then d/dpsi and d2/dpsi2 of the same
  std::vector<double> coefficients_[2];
  // Mean drift force (surge, sway, body axes) for this macro step.
  double drift_body_[2] = {0, 0};
  double drift_yaw_ = 0.0;  // mean yaw moment (database drift only)
  // The RAO coefficients are refreshed when the sets change or the heading moved by more than 0.002 rad since the
  // last refresh; in between the heading slope carries them (exact inside a table interval).
  std::uint64_t coefficient_generation_ = ~std::uint64_t{0};
  double coefficient_heading_ = 0.0;
  bool drift_ramp_was_active_ = false;
  // Forces of the last right-hand-side evaluation (for the outputs) and scratch for the accelerations.
  double last_wave_[6] = {0}, last_wind_[6] = {0};
  // The wave phases of both sets, anchored exactly at wave_anchor_ = (t, north, east) (declared state) and rotated
  // from there (ocean/wave_phasors.hpp), and their cos/sin at the last evaluation (scratch of the right-hand side).
  double wave_anchor_[3] = {0, 0, 0};
  bool wave_anchor_set_ = false;
  ocean::WavePhasors phasors_[2];
  mutable std::vector<double> wave_cos_[2], wave_sin_[2];
  std::vector<double> xdot_scratch_;  // state_size()

  // ---- database mode (hydro_database set; docs/models/vessel.md "Cummins' equation") ----
  struct MemoryKernel {
    int row = 0, col = 0, order = 0;
    std::size_t offset = 0;        // first state in x (after the 12 rigid-body states)
    std::vector<double> a, b, c;   // row-major order x order, order, order
  };
  bool use_database_ = false;
  seakeeping::HydroDatabase database_;
  seakeeping::RadiationModel memory_model_;
  std::vector<MemoryKernel> memory_;
  std::size_t memory_state_count_ = 0;
  double mass_inverse_[36] = {0};      // (M_RB + A(inf))^-1 at the CG, row-major
  double added_mass_infinite_[36] = {0};
  double restoring_matrix_[36] = {0};  // C at the CG, row-major
  ForceRaoTable drift_table_;          // mean drift per amplitude^2 in the re parts; empty: the built-in drift
};

}  // namespace marops::models
