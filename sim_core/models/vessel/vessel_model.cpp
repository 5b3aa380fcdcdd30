#include "marops/models/vessel/vessel_model.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "marops/core/error.hpp"

namespace marops::models {

namespace {
constexpr double pi = 3.14159265358979323846;
const char* const dof_names[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
const char* const direction_note = " (coming from, clockwise from north)";

void cross(const double* a, const double* b, double* out) {
  out[0] = a[1] * b[2] - a[2] * b[1];
  out[1] = a[2] * b[0] - a[0] * b[2];
  out[2] = a[0] * b[1] - a[1] * b[0];
}

// Rotation body -> NED (zyx Euler angles), row-major.
void rotation(double roll, double pitch, double yaw, double* r) {
  const double cf = std::cos(roll), sf = std::sin(roll), ct = std::cos(pitch), st = std::sin(pitch);
  const double cp = std::cos(yaw), sp = std::sin(yaw);
  r[0] = cp * ct;
  r[1] = -sp * cf + cp * st * sf;
  r[2] = sp * sf + cp * cf * st;
  r[3] = sp * ct;
  r[4] = cp * cf + sf * st * sp;
  r[5] = -cp * sf + st * sp * cf;
  r[6] = -st;
  r[7] = ct * sf;
  r[8] = ct * cf;
}
void rotate(const double* r, const double* v, double* out) {  // R v
  for (int i = 0; i < 3; ++i) out[i] = r[3 * i] * v[0] + r[3 * i + 1] * v[1] + r[3 * i + 2] * v[2];
}
void rotate_transposed(const double* r, const double* v, double* out) {  // R^T v
  for (int i = 0; i < 3; ++i) out[i] = r[i] * v[0] + r[3 + i] * v[1] + r[6 + i] * v[2];
}
}  // namespace

VesselModel::VesselModel()
    : ContinuousComponent("VesselModel",
                          "Fossen 6-DOF vessel in waves, wind and current (R/V Gunnerus after 2019 by default); body "
                          "axes x fwd, y stbd, z down at the CG; directions coming from, clockwise from north",
                          IntegratorOptions::Method::adams) {
  // ---- inputs: point forces ----
  for (int i = 0; i < body_force_count; ++i) {
    const std::string base = "additionalBodyForce[" + std::to_string(i) + "].";
    const char* axes[3] = {"surge", "sway", "heave"};
    const char* pos[3] = {"xpos", "ypos", "zpos"};
    const char* pos_note[3] = {"forward of the aft perpendicular", "to starboard of the centreline", "UP from the baseline"};
    for (int k = 0; k < 3; ++k) {
      real(base + "force." + axes[k], &body_force_[i].force[k], Causality::input, "N",
           std::string("external force in body axes (") + axes[k] + ")");
    }
    for (int k = 0; k < 3; ++k) {
      real(base + "pointOfAttackRel2APAndBL." + pos[k], &body_force_[i].point[k], Causality::input, "m",
           std::string("point of attack, ") + pos_note[k]);
    }
  }
  for (int j = 0; j < ned_force_count; ++j) {
    const std::string base = "additionalNedForce[" + std::to_string(j) + "].";
    const char* axes[3] = {"north", "east", "down"};
    const char* pos[3] = {"xpos", "ypos", "zpos"};
    const char* pos_note[3] = {"forward of the aft perpendicular", "to starboard of the centreline", "UP from the baseline"};
    for (int k = 0; k < 3; ++k) {
      real(base + "force." + axes[k], &ned_force_[j].force[k], Causality::input, "N",
           std::string("external force in NED axes (") + axes[k] + ")");
    }
    for (int k = 0; k < 3; ++k) {
      real(base + "pointOfAttackRel2APAndBL." + pos[k], &ned_force_[j].point[k], Causality::input, "m",
           std::string("point of attack fixed in the ship, ") + pos_note[k]);
    }
  }
  // ---- inputs: environment (start values from the scenario; changes ramp over environment_ramp_time) ----
  real("wave_height", &wave_height_, Causality::input, "m", "significant wave height Hs (regular: crest-to-trough height)");
  real("peak_period", &peak_period_, Causality::input, "s", "spectral peak period Tp (regular: wave period)");
  real("wave_direction", &wave_direction_, Causality::input, "rad", std::string("mean wave direction") + direction_note);
  integer("wave_spectrum", &wave_spectrum_, Causality::input,
          "0 calm, 1 JONSWAP, 2 Pierson-Moskowitz, 3 regular, 4 custom table (spectrum_file), 5 measured series "
          "(wave_series_file)");
  real("global_cur_vel", &current_speed_, Causality::input, "m/s", "current speed");
  real("global_cur_dir", &current_direction_, Causality::input, "rad", std::string("current direction") + direction_note);
  real("input_global_wind_vel", &wind_speed_, Causality::input, "m/s", "mean wind speed at 10 m");
  real("input_global_wind_dir", &wind_direction_, Causality::input, "rad", std::string("wind direction") + direction_note);

  // ---- parameters ----
  real("initial_north_position", &initial_north_, Causality::parameter, "m", "initial CG north");
  real("initial_east_position", &initial_east_, Causality::parameter, "m", "initial CG east");
  real("initial_down_position", &initial_down_, Causality::parameter, "m", "initial CG down (0: calm-water equilibrium)")
      .range(-10.0, 10.0);
  real("initial_heading", &initial_heading_, Causality::parameter, "rad", "initial heading, clockwise from north");
  real("initial_roll", &initial_roll_, Causality::parameter, "rad", "initial roll (starboard down positive)").range(-1.0, 1.0);
  real("initial_pitch", &initial_pitch_, Causality::parameter, "rad", "initial pitch (bow up positive)").range(-1.0, 1.0);
  real("initial_surge_velocity", &initial_surge_velocity_, Causality::parameter, "m/s", "initial surge velocity")
      .range(-20.0, 20.0);
  real("mass", &mass_kg_, Causality::parameter, "kg", "rigid-body mass (weight equals buoyancy at down = 0)").min(1.0);
  const char* rot[3] = {"roll", "pitch", "yaw"};
  for (int k = 0; k < 3; ++k) {
    real(std::string("radius_of_gyration_") + rot[k], &radius_gyration_[k], Causality::parameter, "m",
         std::string("radius of gyration about the CG, ") + rot[k])
        .min(1e-3);
  }
  for (int d = 0; d < 6; ++d) {
    real(std::string("added_mass_") + dof_names[d], &added_mass_[d], Causality::parameter, d < 3 ? "kg" : "kg.m2",
         std::string("zero-frequency-like added mass, ") + dof_names[d])
        .min(0.0);
  }
  for (int d = 0; d < 6; ++d) {
    real(std::string("linear_damping_") + dof_names[d], &linear_damping_[d], Causality::parameter,
         d < 3 ? "N.s/m" : "N.m.s/rad", std::string("linear damping, ") + dof_names[d])
        .min(0.0);
  }
  const int ratio_dof[3] = {2, 3, 4};
  for (int k = 0; k < 3; ++k) {
    real(std::string("damping_ratio_") + dof_names[ratio_dof[k]], &damping_ratio_[k], Causality::parameter, "",
         std::string("extra linear damping as a fraction of critical, ") + dof_names[ratio_dof[k]])
        .range(0.0, 2.0);
  }
  const char* quad[4] = {"surge", "sway", "roll", "yaw"};
  const char* quad_unit[4] = {"kg/m", "kg/m", "kg.m2", "kg.m2"};
  for (int k = 0; k < 4; ++k) {
    real(std::string("quadratic_damping_") + quad[k], &quadratic_damping_[k], Causality::parameter, quad_unit[k],
         std::string("quadratic damping |x| x, ") + quad[k])
        .min(0.0);
  }
  real("water_density", &water_density_, Causality::parameter, "kg/m3", "sea water density").range(900.0, 1100.0);
  real("air_density", &air_density_, Causality::parameter, "kg/m3", "air density").range(0.5, 2.0);
  real("gravity", &gravity_, Causality::parameter, "m/s2", "acceleration of gravity").range(9.0, 10.5);
  real("displaced_volume", &displaced_volume_, Causality::parameter, "m3", "displaced volume").min(1e-3);
  real("waterplane_area", &waterplane_area_, Causality::parameter, "m2", "waterplane area").min(1e-3);
  real("metacentric_height_transverse", &gm_transverse_, Causality::parameter, "m", "GM_T").min(1e-4);
  real("metacentric_height_longitudinal", &gm_longitudinal_, Causality::parameter, "m", "GM_L").min(1e-4);
  real("restoring_heave_pitch", &restoring_heave_pitch_, Causality::parameter, "N/rad",
       "heave-pitch restoring coupling C35 = C53");
  real("length_between_perpendiculars", &lpp_, Causality::parameter, "m", "Lpp").min(0.1);
  real("length_overall", &loa_, Causality::parameter, "m", "Loa").min(0.1);
  real("beam", &beam_, Causality::parameter, "m", "moulded beam").min(0.1);
  real("draught", &draught_, Causality::parameter, "m", "draught at the CG's station").min(0.01);
  real("lcg_rel_ap", &lcg_rel_ap_, Causality::parameter, "m", "CG forward of the aft perpendicular");
  real("tcg_rel_cl", &tcg_rel_cl_, Causality::parameter, "m", "CG to starboard of the centreline");
  real("vcg_rel_bl", &vcg_rel_bl_, Causality::parameter, "m", "CG above the baseline (KG)");
  real("frontal_projected_area", &frontal_area_, Causality::parameter, "m2", "wind: frontal projected area A_F").min(0.0);
  real("lateral_projected_area", &lateral_area_, Causality::parameter, "m2", "wind: lateral projected area A_L").min(1e-3);
  real("wind_lateral_centre_x", &wind_centre_x_, Causality::parameter, "m",
       "wind: centre of the lateral area, forward of midship (s_L)");
  real("wind_lateral_centre_height", &wind_centre_height_, Causality::parameter, "m",
       "wind: centre of the lateral area above the waterline (s_H)")
      .min(0.0);
  real("wind_cd_transverse", &wind_cd_transverse_, Causality::parameter, "", "Blendermann C_Dt").range(0.0, 3.0);
  real("wind_cd_longitudinal_head", &wind_cd_head_, Causality::parameter, "", "Blendermann C_DlAF, head wind").range(0.0, 3.0);
  real("wind_cd_longitudinal_stern", &wind_cd_stern_, Causality::parameter, "", "Blendermann C_DlAF, stern wind").range(0.0, 3.0);
  real("wind_delta", &wind_delta_, Causality::parameter, "", "Blendermann cross-force parameter delta").range(0.0, 1.0);
  real("wind_kappa", &wind_kappa_, Causality::parameter, "", "Blendermann rolling-moment factor kappa").range(0.0, 5.0);
  integer("wind_gust_spectrum", &wind_gust_spectrum_, Causality::parameter, "gust spectrum: 0 none, 1 Harris, 2 NORSOK")
      .range(0, 2);
  integer("wind_gust_components", &wind_gust_components_, Causality::parameter, "number of gust components").range(1, 1000);
  integer("wave_components", &wave_components_, Causality::parameter, "number of wave components N").range(1, 5000);
  integer("wave_spreading", &wave_spreading_, Causality::parameter, "0 long-crested, 1 cos^2, 2 cos-2s").range(0, 2);
  real("wave_min_frequency", &wave_min_frequency_, Causality::parameter, "rad/s", "lower end of the frequency grid")
      .min(1e-3);
  real("wave_max_frequency", &wave_max_frequency_, Causality::parameter, "rad/s", "upper end of the frequency grid")
      .max(20.0);
  real("jonswap_gamma", &jonswap_gamma_, Causality::parameter, "", "JONSWAP peak enhancement gamma").range(1.0, 10.0);
  real("wave_spreading_s", &wave_spreading_s_, Causality::parameter, "", "cos-2s spreading exponent s").range(0.5, 100.0);
  string("spectrum_file", &spectrum_file_, Causality::parameter,
         "CSV omega_rad_s, density_m2s_per_rad for wave_spectrum 4 (relative to the scenario file)");
  string("wave_series_file", &wave_series_file_, Causality::parameter,
         "CSV time_s, elevation_m (even steps) for wave_spectrum 5 (relative to the scenario file)");
  string("rao_file", &rao_file_, Causality::parameter,
         "force RAO CSV (relative to the scenario file); empty: the built-in equivalent-box Froude-Krylov table");
  real("wave_force_scale", &wave_force_scale_, Causality::parameter, "", "factor on the first-order wave forces").range(0.0, 10.0);
  real("wave_drift_scale", &wave_drift_scale_, Causality::parameter, "", "factor on the mean wave drift").range(0.0, 10.0);
  real("environment_ramp_time", &environment_ramp_time_, Causality::parameter, "s",
       "time over which a change of waves, current or wind ramps in")
      .range(0.0, 3600.0);

  // ---- outputs ----
  real("cg_x_rel_ap", &cg_x_rel_ap_, Causality::output, "m", "CG forward of the aft perpendicular");
  real("cg_y_rel_cl", &cg_y_rel_cl_, Causality::output, "m", "CG to starboard of the centreline");
  real("cg_z_rel_bl", &cg_z_rel_bl_, Causality::output, "m", "CG above the baseline");
  const char* ned[3] = {"north", "east", "down"};
  const char* lin[3] = {"surge", "sway", "heave"};
  for (int k = 0; k < 3; ++k) real(std::string("cgShipMotion.ned.") + ned[k], &ned_[k], Causality::output, "m", "CG position in NED");
  for (int k = 0; k < 3; ++k) {
    real(std::string("cgShipMotion.angularDisplacement.") + rot[k], &angles_[k], Causality::output, "rad",
         k == 2 ? "yaw (heading, clockwise from north, continuous: not wrapped)" : "Euler angle (zyx)");
  }
  for (int k = 0; k < 3; ++k) {
    real(std::string("cgShipMotion.linearVelocity.") + lin[k], &linear_velocity_[k], Causality::output, "m/s", "CG velocity, body axes");
  }
  for (int k = 0; k < 3; ++k) {
    real(std::string("cgShipMotion.angularVelocity.") + rot[k], &angular_velocity_[k], Causality::output, "rad/s",
         "angular velocity, body axes (p, q, r)");
  }
  for (int k = 0; k < 3; ++k) {
    real(std::string("cgShipMotion.linearAcceleration.") + lin[k], &linear_acceleration_[k], Causality::output, "m/s2",
         "time derivative of the body-axis velocity");
  }
  for (int k = 0; k < 3; ++k) {
    real(std::string("cgShipMotion.angularAcceleration.") + rot[k], &angular_acceleration_[k], Causality::output,
         "rad/s2", "time derivative of the body-axis angular velocity");
  }
  for (int k = 0; k < 3; ++k) {
    real(std::string("cgShipMotion.nedVelocity.") + ned[k], &ned_velocity_[k], Causality::output, "m/s", "CG velocity in NED");
  }
  real("wave_elevation", &wave_elevation_, Causality::output, "m", "wave elevation at the CG's horizontal position");
  for (int d = 0; d < 6; ++d) {
    const char* unit = d < 3 ? "N" : "N.m";
    real(std::string("waveForce.") + dof_names[d], &wave_force_out_[d], Causality::output, unit,
         "first-order wave force plus mean drift, body axes at the CG");
    real(std::string("windForce.") + dof_names[d], &wind_force_out_[d], Causality::output, unit, "wind force, body axes at the CG");
    real(std::string("externalForce.") + dof_names[d], &external_force_out_[d], Causality::output, unit,
         "sum of the additional point forces, body axes at the CG");
  }
}

ocean::EnvironmentTarget VesselModel::environment_target() const {
  ocean::EnvironmentTarget t;
  t.kind = static_cast<ocean::WaveKind>(wave_spectrum_);
  t.hs_m = wave_height_;
  t.tp_s = peak_period_;
  t.wave_direction_rad = wave_direction_;
  t.current_speed = current_speed_;
  t.current_direction_rad = current_direction_;
  t.wind_speed = wind_speed_;
  t.wind_direction_rad = wind_direction_;
  return t;
}

void VesselModel::initialize_model() {
  // Combinations the per-parameter ranges cannot express.
  if (!(wave_max_frequency_ > wave_min_frequency_)) {
    fail_parameter("wave_max_frequency", "must be greater than wave_min_frequency");
  }
  if (lcg_rel_ap_ < -loa_ || lcg_rel_ap_ > loa_) fail_parameter("lcg_rel_ap", "must lie within the hull length");
  if (vcg_rel_bl_ < 0.0) fail_parameter("vcg_rel_bl", "must be >= 0 (above the baseline)");
  if (displaced_volume_ > waterplane_area_ * draught_ * 1.5) {
    fail_parameter("displaced_volume", "is larger than 1.5 x waterplane_area x draught");
  }

  // Mass, inertia, restoring, damping.
  for (int k = 0; k < 3; ++k) inertia_[k] = mass_kg_ * radius_gyration_[k] * radius_gyration_[k];
  for (int d = 0; d < 6; ++d) mass_total_[static_cast<std::size_t>(d)] = (d < 3 ? mass_kg_ : inertia_[d - 3]) + added_mass_[d];
  const double rg = water_density_ * gravity_;
  for (double& c : restoring_) c = 0.0;
  restoring_[2] = rg * waterplane_area_;
  restoring_[3] = rg * displaced_volume_ * gm_transverse_;
  restoring_[4] = rg * displaced_volume_ * gm_longitudinal_;
  for (int d = 0; d < 6; ++d) damping_linear_total_[d] = linear_damping_[d];
  for (int k = 0; k < 3; ++k) {
    const int d = ratio_dof_index(k);
    damping_linear_total_[d] += 2.0 * damping_ratio_[k] * std::sqrt(restoring_[d] * mass_total_[static_cast<std::size_t>(d)]);
  }

  // Data files, relative to the scenario's directory.
  auto resolve = [&](const std::string& file) {
    std::filesystem::path p(file);
    if (p.is_relative() && !context().data_directory.empty()) p = std::filesystem::path(context().data_directory) / p;
    return p.string();
  };
  if (!rao_file_.empty()) {
    try {
      rao_ = load_force_rao_csv(resolve(rao_file_));
    } catch (const Error& e) {
      fail_parameter("rao_file", std::string("cannot be used: ") + e.what());
    }
  } else {
    BoxHull hull;
    hull.lpp = lpp_;
    hull.beam = beam_;
    hull.draught = draught_;
    hull.displaced_volume = displaced_volume_;
    hull.waterplane_area = waterplane_area_;
    hull.lcg_rel_ap = lcg_rel_ap_;
    hull.vcg_rel_bl = vcg_rel_bl_;
    hull.water_density = water_density_;
    hull.gravity = gravity_;
    hull.restoring_roll = restoring_[3];
    hull.restoring_pitch = restoring_[4];
    rao_ = box_froude_krylov_rao(hull, default_rao_omegas(), default_rao_headings());
  }

  ocean::EnvironmentSettings settings;
  settings.wave_components = static_cast<int>(wave_components_);
  settings.omega_min = wave_min_frequency_;
  settings.omega_max = wave_max_frequency_;
  settings.gamma = jonswap_gamma_;
  settings.spreading = static_cast<ocean::Spreading>(wave_spreading_);
  settings.spreading_s = wave_spreading_s_;
  settings.gravity = gravity_;
  settings.ramp_time_s = environment_ramp_time_;
  settings.gust = static_cast<ocean::GustSpectrum>(wind_gust_spectrum_);
  settings.gust_components = static_cast<int>(wind_gust_components_);
  if (!spectrum_file_.empty()) {
    try {
      settings.custom_table = ocean::load_spectrum_table(resolve(spectrum_file_));
    } catch (const Error& e) {
      fail_parameter("spectrum_file", std::string("cannot be used: ") + e.what());
    }
  } else if (wave_spectrum_ == 4) {
    fail_parameter("spectrum_file", "is required when wave_spectrum is 4 (custom table)");
  }
  if (!wave_series_file_.empty()) {
    std::vector<std::pair<double, double>> rows;
    try {
      rows = ocean::read_two_column_csv(resolve(wave_series_file_), "wave series");
    } catch (const Error& e) {
      fail_parameter("wave_series_file", std::string("cannot be used: ") + e.what());
    }
    const double dt = rows[1].first - rows[0].first;
    if (!(dt > 0.0)) fail_parameter("wave_series_file", "times must increase");
    std::vector<double> eta;
    for (std::size_t i = 0; i < rows.size(); ++i) {
      if (i > 0 && std::fabs(rows[i].first - rows[i - 1].first - dt) > 1e-6 * dt + 1e-9) {
        fail_parameter("wave_series_file", "needs evenly spaced samples (row " + std::to_string(i + 1) + ")");
      }
      eta.push_back(rows[i].second);
    }
    settings.measured = ocean::harmonics_from_series(eta, dt, wave_min_frequency_, wave_max_frequency_,
                                                     static_cast<std::size_t>(wave_components_));
  } else if (wave_spectrum_ == 5) {
    fail_parameter("wave_series_file", "is required when wave_spectrum is 5 (measured series)");
  }
  check_environment_inputs();
  environment_.configure(settings, context().seed);
  environment_.start(to_seconds(context().start_time), environment_target());

  const std::size_t capacity = std::max<std::size_t>({static_cast<std::size_t>(wave_components_), settings.measured.size(), 1});
  for (auto& c : coefficients_) c.assign(capacity * 12, 0.0);

  cg_x_rel_ap_ = lcg_rel_ap_;
  cg_y_rel_cl_ = tcg_rel_cl_;
  cg_z_rel_bl_ = vcg_rel_bl_;
  const double eta0[6] = {initial_north_, initial_east_, initial_down_, initial_roll_, initial_pitch_, initial_heading_};
  compute_external(eta0);
  refresh_wave_coefficients(to_seconds(context().start_time), initial_heading_);
}

void VesselModel::check_environment_inputs() const {
  auto bad = [&](const char* name, const std::string& what) {
    throw_model(instance_name() + " (VesselModel): input '" + name + "' " + what);
  };
  if (!std::isfinite(wave_height_) || wave_height_ < 0.0 || wave_height_ > 30.0) bad("wave_height", "must be in [0, 30] m");
  if (!std::isfinite(peak_period_) || peak_period_ < 1.0 || peak_period_ > 40.0) bad("peak_period", "must be in [1, 40] s");
  if (!std::isfinite(wave_direction_)) bad("wave_direction", "must be finite");
  if (wave_spectrum_ < 0 || wave_spectrum_ > 5) bad("wave_spectrum", "must be 0..5");
  if (!std::isfinite(current_speed_) || current_speed_ < 0.0 || current_speed_ > 10.0) bad("global_cur_vel", "must be in [0, 10] m/s");
  if (!std::isfinite(current_direction_)) bad("global_cur_dir", "must be finite");
  if (!std::isfinite(wind_speed_) || wind_speed_ < 0.0 || wind_speed_ > 80.0) bad("input_global_wind_vel", "must be in [0, 80] m/s");
  if (!std::isfinite(wind_direction_)) bad("input_global_wind_dir", "must be finite");
}

// Internal state beyond the bound variables: the environment (targets, ramps) and the RAO-coefficient cache key, so
// that a restored run continues bit-identically (the coefficients are rebuilt at the saved heading).
void VesselModel::save_internal(ComponentState& s) const {
  environment_.save(s.reals);
  s.reals.insert(s.reals.end(), {coefficient_heading_, drift_body_[0], drift_body_[1], drift_ramp_was_active_ ? 1.0 : 0.0});
  s.reals.insert(s.reals.end(), external_body_, external_body_ + 6);
}

void VesselModel::restore_internal(const ComponentState& s, std::size_t& r, std::size_t& /*k*/) {
  environment_.restore(s.reals, r);
  const double heading = s.reals.at(r);
  coefficient_generation_ = ~std::uint64_t{0};
  coefficient_heading_ = heading;
  refresh_wave_coefficients(0.0, heading);  // rebuilds the coefficients at the saved heading
  drift_body_[0] = s.reals.at(r + 1);
  drift_body_[1] = s.reals.at(r + 2);
  drift_ramp_was_active_ = s.reals.at(r + 3) != 0.0;
  r += 4;
  for (double& e : external_body_) e = s.reals.at(r++);
}

void VesselModel::initial_state(double* x) {
  x[0] = initial_north_;
  x[1] = initial_east_;
  x[2] = initial_down_;
  x[3] = initial_roll_;
  x[4] = initial_pitch_;
  x[5] = initial_heading_;
  for (int k = 6; k < 12; ++k) x[k] = 0.0;
  x[6] = initial_surge_velocity_;
}

void VesselModel::before_step(time_ns t, time_ns dt) {
  check_environment_inputs();
  const double t_s = to_seconds(t);
  environment_.update(t_s, environment_target());
  const double* x = state();
  compute_external(x);
  refresh_wave_coefficients(t_s + 0.5 * to_seconds(dt), x[5]);
}

void VesselModel::compute_external(const double* eta) {
  for (double& v : external_body_) v = 0.0;
  auto add = [&](const double* f_body, const double* point) {
    const double lever[3] = {point[0] - lcg_rel_ap_, point[1] - tcg_rel_cl_, -(point[2] - vcg_rel_bl_)};
    double m[3];
    cross(lever, f_body, m);
    for (int k = 0; k < 3; ++k) {
      external_body_[k] += f_body[k];
      external_body_[3 + k] += m[k];
    }
  };
  for (const auto& f : body_force_) add(f.force, f.point);
  // NED forces are turned into the heading-aligned level frame (yaw only), consistent with the linear restoring
  // about the level equilibrium: a vertical load on a heeled hull then gives no spurious sway force.
  const double cy = std::cos(eta[5]), sy = std::sin(eta[5]);
  for (const auto& f : ned_force_) {
    const double fb[3] = {cy * f.force[0] + sy * f.force[1], -sy * f.force[0] + cy * f.force[1], f.force[2]};
    add(fb, f.point);
  }
}

void VesselModel::refresh_wave_coefficients(double t_mid, double heading) {
  // Per component: the RAO at its frequency and its heading relative to the bow (propagation direction = coming-from
  // direction + pi), times the force scale; refreshed when the sets change or the heading moved by > 0.002 rad.
  const bool refresh = environment_.generation() != coefficient_generation_ ||
                       std::fabs(heading - coefficient_heading_) > 0.002;
  if (refresh) {
    coefficient_generation_ = environment_.generation();
    coefficient_heading_ = heading;
    for (int s = 0; s < 2; ++s) {
      const auto& comps = environment_.components(s);
      double* c = coefficients_[s].data();
      for (std::size_t i = 0; i < comps.size(); ++i) {
        rao_.interpolate(comps[i].omega, comps[i].direction + pi - heading, c + 12 * i);
        for (int k = 0; k < 12; ++k) c[12 * i + static_cast<std::size_t>(k)] *= wave_force_scale_;
      }
    }
  }
  // The mean drift of the whole sea at the coefficient heading; it changes only with the sets, the heading and
  // during a wave ramp (and once more when a ramp has ended).
  const bool ramp = environment_.wave_ramp_active(t_mid);
  if (!refresh && !ramp && !drift_ramp_was_active_) return;
  drift_ramp_was_active_ = ramp;
  double w_target, w_origin;
  environment_.wave_weights(t_mid, w_target, w_origin);
  const double weights[2] = {w_target, w_origin};
  const double rg = water_density_ * gravity_;
  const double length = waterplane_area_ / beam_;
  const double depth = displaced_volume_ / waterplane_area_;
  const bool coherent = environment_.coherent();
  drift_body_[0] = drift_body_[1] = 0.0;
  for (int s = 0; s < (coherent ? 1 : 2); ++s) {
    const auto& comps = environment_.components(s);
    const auto& other = environment_.components(1);
    for (std::size_t i = 0; i < comps.size(); ++i) {
      // Mean drift (docs/models/vessel.md): 1/2 rho g a^2 R(k) (B |cos beta| + L |sin beta|) along the propagation,
      // with the reflection coefficient R = 1 - exp(-2 k depth) (long waves pass, short waves reflect).
      double amplitude = weights[s] * comps[i].amplitude;
      if (coherent && w_origin != 0.0 && i < other.size()) amplitude += w_origin * other[i].amplitude;
      const double beta = comps[i].direction + pi - coefficient_heading_;
      const double reflection = 1.0 - std::exp(-2.0 * comps[i].wavenumber * depth);
      const double cb = std::cos(beta), sb = std::sin(beta);
      const double magnitude = 0.5 * rg * amplitude * amplitude * reflection * (beam_ * std::fabs(cb) + length * std::fabs(sb));
      drift_body_[0] += wave_drift_scale_ * magnitude * cb;
      drift_body_[1] += wave_drift_scale_ * magnitude * sb;
    }
  }
}

void VesselModel::compute_waves(double t, const double* x, double* tau) const {
  for (int d = 0; d < 6; ++d) tau[d] = 0.0;
  tau[0] = drift_body_[0];
  tau[1] = drift_body_[1];
  double w_target, w_origin;
  environment_.wave_weights(t, w_target, w_origin);
  const double north = x[0], east = x[1];
  const auto& a = environment_.components(0);
  const auto& b = environment_.components(1);
  auto accumulate = [&](const std::vector<ocean::WaveComponent>& comps, const double* coef, const std::vector<ocean::WaveComponent>* blend,
                        double w_main, double w_blend) {
    double sum[6] = {0, 0, 0, 0, 0, 0};
    for (std::size_t i = 0; i < comps.size(); ++i) {
      const auto& c = comps[i];
      const double amplitude = blend ? w_main * c.amplitude + w_blend * (*blend)[i].amplitude : w_main * c.amplitude;
      const double theta = c.omega * t + c.k_north * north + c.k_east * east + c.phase;
      const double ac = amplitude * std::cos(theta), as = amplitude * std::sin(theta);
      const double* f = coef + 12 * i;
      for (int d = 0; d < 6; ++d) sum[d] += f[2 * d] * ac - f[2 * d + 1] * as;
    }
    for (int d = 0; d < 6; ++d) tau[d] += sum[d];
  };
  if (w_origin == 0.0) {
    accumulate(a, coefficients_[0].data(), nullptr, 1.0, 0.0);
  } else if (environment_.coherent()) {
    accumulate(a, coefficients_[0].data(), &b, w_target, w_origin);
  } else {
    accumulate(a, coefficients_[0].data(), nullptr, w_target, 0.0);
    accumulate(b, coefficients_[1].data(), nullptr, w_origin, 0.0);
  }
}

void VesselModel::compute_wind(double t, const double* x, double* tau) const {
  for (int d = 0; d < 6; ++d) tau[d] = 0.0;
  double wn, we;
  environment_.wind_ned(t, wn, we);
  const double psi = x[5];
  // Air velocity relative to the ship, body axes (horizontal plane).
  const double u_rw = wn * std::cos(psi) + we * std::sin(psi) - x[6];
  const double v_rw = -wn * std::sin(psi) + we * std::cos(psi) - x[7];
  const double v2 = u_rw * u_rw + v_rw * v_rw;
  if (v2 == 0.0) return;
  // Angle the relative wind comes from, relative to the bow, clockwise: 0 head wind, pi/2 from starboard.
  const double gamma = std::atan2(-v_rw, -u_rw);
  const double q = 0.5 * air_density_ * v2;
  const double cd_l_af = std::fabs(gamma) <= 0.5 * pi ? wind_cd_head_ : wind_cd_stern_;
  const double cd_l = cd_l_af * frontal_area_ / lateral_area_;
  const double s2g = std::sin(2.0 * gamma);
  const double den = 1.0 - 0.5 * wind_delta_ * (1.0 - cd_l / wind_cd_transverse_) * s2g * s2g;
  const double cx = cd_l_af * std::cos(gamma) / den;
  const double cy = wind_cd_transverse_ * std::sin(gamma) / den;
  tau[0] = -q * cx * frontal_area_;
  tau[1] = -q * cy * lateral_area_;
  // Roll: the side force acts kappa s_H above the waterline; the waterline is (draught - KG) below the CG.
  tau[3] = (wind_kappa_ * wind_centre_height_ + draught_ - vcg_rel_bl_) * tau[1];
  // Yaw: centre of pressure at s_L - 0.18 (|gamma| - pi/2) Loa forward of midship (Blendermann), lever from the CG.
  const double x_cp = wind_centre_x_ - 0.18 * (std::fabs(gamma) - 0.5 * pi) * loa_ + 0.5 * lpp_ - lcg_rel_ap_;
  tau[5] = x_cp * tau[1];
}

void VesselModel::derivatives(double t, const double* x, double* xdot) {
  const double* angles = x + 3;
  const double* v = x + 6;   // u, v, w
  const double* w = x + 9;   // p, q, r
  double r[9];
  rotation(angles[0], angles[1], angles[2], r);

  // Kinematics: position rate R v, Euler-angle rate T(Theta) omega.
  rotate(r, v, xdot);
  const double sf = std::sin(angles[0]), cf = std::cos(angles[0]);
  const double ct = std::cos(angles[1]), tt = std::tan(angles[1]);
  xdot[3] = w[0] + sf * tt * w[1] + cf * tt * w[2];
  xdot[4] = cf * w[1] - sf * w[2];
  xdot[5] = (sf * w[1] + cf * w[2]) / ct;

  // Current: body-axis velocity nu_c and its rate R^T a_c - omega x nu_c.
  double cn, ce, can, cae;
  environment_.current_ned(t, cn, ce, can, cae);
  const double c_ned[3] = {cn, ce, 0.0}, a_ned[3] = {can, cae, 0.0};
  double vc[3], ac[3], wxvc[3];
  rotate_transposed(r, c_ned, vc);
  rotate_transposed(r, a_ned, ac);
  cross(w, vc, wxvc);
  const double vr[3] = {v[0] - vc[0], v[1] - vc[1], v[2] - vc[2]};

  // Loads.
  compute_waves(t, x, last_wave_);
  compute_wind(t, x, last_wind_);
  // Linear restoring about the calm-water equilibrium (down = 0, level).
  const double z = x[2], roll = angles[0], pitch = angles[1];
  const double restoring[6] = {0.0, 0.0, restoring_[2] * z + restoring_heave_pitch_ * pitch, restoring_[3] * roll,
                               restoring_[4] * pitch + restoring_heave_pitch_ * z, 0.0};
  // Linear seakeeping convention: wave, wind and hydrostatic forces are computed in the heading-aligned level frame
  // and applied as body-axis forces without a roll/pitch rotation (small angles). Rotating the vertical forces by
  // the wave-frequency roll would give second-order mean sway forces (sin(phi) F3) that linear theory does not have.
  double f_body[3];
  for (int k = 0; k < 3; ++k) f_body[k] = last_wave_[k] + last_wind_[k] - restoring[k];
  double tau[6];
  for (int k = 0; k < 3; ++k) {
    tau[k] = external_body_[k] + f_body[k];
    tau[3 + k] = external_body_[3 + k] + last_wave_[3 + k] + last_wind_[3 + k] - restoring[3 + k];
  }

  // Coriolis-centripetal terms of the horizontal-plane (manoeuvring) motion u, v, r, as in Fossen's unified
  // manoeuvring-seakeeping model: the oscillatory heave, roll and pitch velocities enter the seakeeping part
  // linearly. Applying the full 6-DOF C_RB(nu) and C_A(nu_r) to wave-frequency motions would create spurious mean
  // forces (m p w, A33 p w) that make a rolling, heaving hull drift sideways.
  //   C_RB nu = m [-r v, r u, 0; 0, 0, 0];  C_A(nu_r) nu_r = [-r A22 v_r, r A11 u_r, 0; 0, 0, (A22 - A11) u_r v_r]
  const double r_yaw = w[2];
  const double coriolis[6] = {-mass_kg_ * r_yaw * v[1] - added_mass_[1] * r_yaw * vr[1],
                              mass_kg_ * r_yaw * v[0] + added_mass_[0] * r_yaw * vr[0],
                              0.0,
                              0.0,
                              0.0,
                              (added_mass_[1] - added_mass_[0]) * vr[0] * vr[1]};

  const double nu_r[6] = {vr[0], vr[1], vr[2], w[0], w[1], w[2]};
  double damping[6];
  for (int d = 0; d < 6; ++d) damping[d] = damping_linear_total_[d] * nu_r[d];
  damping[0] += quadratic_damping_[0] * std::fabs(vr[0]) * vr[0];
  damping[1] += quadratic_damping_[1] * std::fabs(vr[1]) * vr[1];
  damping[3] += quadratic_damping_[2] * std::fabs(w[0]) * w[0];
  damping[5] += quadratic_damping_[3] * std::fabs(w[2]) * w[2];

  for (int k = 0; k < 3; ++k) {
    const double rhs = tau[k] - coriolis[k] - damping[k] +
                       added_mass_[k] * (ac[k] - wxvc[k]);
    xdot[6 + k] = rhs / mass_total_[static_cast<std::size_t>(k)];
  }
  // (the current-rate term M_A nu_c_dot above uses nu_c_dot = R^T a_c - w x nu_c)
  for (int k = 0; k < 3; ++k) {
    const double rhs = tau[3 + k] - coriolis[3 + k] - damping[3 + k];
    xdot[9 + k] = rhs / mass_total_[static_cast<std::size_t>(3 + k)];
  }
}

void VesselModel::update_outputs(double t, const double* x) {
  derivatives(t, x, xdot_scratch_);
  for (int k = 0; k < 3; ++k) {
    ned_[k] = x[k];
    angles_[k] = x[3 + k];
    linear_velocity_[k] = x[6 + k];
    angular_velocity_[k] = x[9 + k];
    linear_acceleration_[k] = xdot_scratch_[6 + k];
    angular_acceleration_[k] = xdot_scratch_[9 + k];
    ned_velocity_[k] = xdot_scratch_[k];
  }
  wave_elevation_ = environment_.elevation(t, x[0], x[1]);
  for (int d = 0; d < 6; ++d) {
    wave_force_out_[d] = last_wave_[d];
    wind_force_out_[d] = last_wind_[d];
    external_force_out_[d] = external_body_[d];
  }
}

}  // namespace marops::models
