#include "marops/models/vessel/vessel_model.hpp"

#include <initializer_list>
#include <string>
#include <vector>

#include "marops/core/math/constants.hpp"

namespace marops::models {

namespace {
const char* const dof_names[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
const char* const direction_note = " (coming from, clockwise from north)";
}  // namespace

// The variables (inputs, parameters, outputs) and the declared state of the vessel model.
VesselModel::VesselModel()
    : ContinuousComponent("VesselModel",
                          "Fossen 6-DOF vessel in waves, wind and current (R/V Gunnerus after 2019 by default); body "
                          "axes x fwd, y stbd, z down at the CG; directions coming from, clockwise from north",
                          IntegratorOptions::Method::adams) {
  // ---- inputs: point forces: a force (body or NED axes) and its point of attack rel. AP/BL ----
  const auto point_force = [this](const std::string& base, PointForce& f, std::initializer_list<const char*> axes,
                                  const char* axes_note, const char* point_note) {
    std::vector<std::string> force_names, point_names;
    for (const char* a : axes) force_names.push_back(base + "force." + a);
    for (const char* p : {"xpos", "ypos", "zpos"}) point_names.push_back(base + "pointOfAttackRel2APAndBL." + p);
    real_vector(force_names, f.force, Causality::input, {"N"}, std::string("external force in ") + axes_note);
    real_vector(point_names, f.point, Causality::input, {"m"},
                std::string("point of attack") + point_note +
                    ": forward of the aft perpendicular, to starboard of the centreline, UP from the baseline");
  };
  for (int i = 0; i < body_force_count; ++i) {
    point_force("additionalBodyForce[" + std::to_string(i) + "].", body_force_[i], {"surge", "sway", "heave"},
                "body axes", "");
  }
  for (int j = 0; j < ned_force_count; ++j) {
    point_force("additionalNedForce[" + std::to_string(j) + "].", ned_force_[j], {"north", "east", "down"}, "NED axes",
                " (fixed in the ship)");
  }
  // ---- inputs: environment (start values from the scenario; changes ramp over environment_ramp_time) ----
  // Their ranges are what the model is valid for (check_environment_inputs refuses anything else, reading them from
  // here); directions within one turn either way.
  for (int k = 0; k < ocean::max_wave_systems; ++k) {
    // System 1: wave_height ... (the names of the single-system sea); system k: wave<k>_height ...
    const std::string prefix = k == 0 ? "wave_" : "wave" + std::to_string(k + 1) + "_";
    const std::string system = k == 0 ? "" : " of wave system " + std::to_string(k + 1);
    ocean::WaveSystemTarget& w = environment_input_.waves[k];
    if (k > 0) wave_systems_[k].spectrum = 1;  // JONSWAP: the system is on as soon as its Hs is set
    real(k == 0 ? "wave_height" : prefix + "height", &w.hs_m, Causality::input, "m",
         "significant wave height Hs (regular: crest-to-trough height)" + system + (k == 0 ? "" : " (0: off)"))
        .range(0.0, 30.0);
    real(k == 0 ? "peak_period" : prefix + "peak_period", &w.tp_s, Causality::input, "s",
         "spectral peak period Tp (regular: wave period)" + system)
        .range(1.0, 40.0);
    real(prefix + "direction", &w.direction_rad, Causality::input, "rad",
         std::string("mean wave direction") + direction_note + system)
        .range(-math::two_pi, math::two_pi);
    if (k == 0) {
      integer("wave_spectrum", &wave_systems_[k].spectrum, Causality::input,
              "0 calm, 1 JONSWAP, 2 Pierson-Moskowitz, 3 regular, 4 custom table (spectrum_file), 5 measured series "
              "(wave_series_file), 6 Torsethaugen (combined wind sea and swell), 7 measured directional spectrum "
              "(directional_spectrum_file)")
          .choices({{0, "calm"}, {1, "jonswap"}, {2, "pierson_moskowitz"}, {3, "regular"}, {4, "custom_table"},
                    {5, "measured_series"}, {6, "torsethaugen"}, {7, "directional_table"}});
    } else {
      integer(prefix + "spectrum", &wave_systems_[k].spectrum, Causality::input,
              "wave system " + std::to_string(k + 1) + ": 0 off, 1 JONSWAP, 2 Pierson-Moskowitz, 3 regular, 4 custom " +
                  "table (" + prefix + "spectrum_file), 6 Torsethaugen")
          .choices({{0, "calm"}, {1, "jonswap"}, {2, "pierson_moskowitz"}, {3, "regular"}, {4, "custom_table"},
                    {6, "torsethaugen"}});
    }
  }
  real("global_cur_vel", &environment_input_.current_speed, Causality::input, "m/s", "current speed").range(0.0, 10.0);
  real("global_cur_dir", &environment_input_.current_direction_rad, Causality::input, "rad", std::string("current direction") + direction_note)
      .range(-math::two_pi, math::two_pi);
  real("input_global_wind_vel", &environment_input_.wind_speed, Causality::input, "m/s", "mean wind speed at 10 m").range(0.0, 80.0);
  real("input_global_wind_dir", &environment_input_.wind_direction_rad, Causality::input, "rad", std::string("wind direction") + direction_note)
      .range(-math::two_pi, math::two_pi);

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
  real("water_density", &hull_.water_density, Causality::parameter, "kg/m3", "sea water density").range(900.0, 1100.0);
  real("air_density", &air_density_, Causality::parameter, "kg/m3", "air density").range(0.5, 2.0);
  real("gravity", &hull_.gravity, Causality::parameter, "m/s2", "acceleration of gravity").range(9.0, 10.5);
  real("displaced_volume", &hull_.displaced_volume, Causality::parameter, "m3", "displaced volume").min(1e-3);
  real("waterplane_area", &hull_.waterplane_area, Causality::parameter, "m2", "waterplane area").min(1e-3);
  real("metacentric_height_transverse", &gm_transverse_, Causality::parameter, "m", "GM_T").min(1e-4);
  real("metacentric_height_longitudinal", &gm_longitudinal_, Causality::parameter, "m", "GM_L").min(1e-4);
  real("restoring_heave_pitch", &restoring_heave_pitch_, Causality::parameter, "N/rad",
       "heave-pitch restoring coupling C35 = C53");
  real("length_between_perpendiculars", &hull_.lpp, Causality::parameter, "m", "Lpp").min(0.1);
  real("length_overall", &loa_, Causality::parameter, "m", "Loa").min(0.1);
  real("beam", &hull_.beam, Causality::parameter, "m", "moulded beam").min(0.1);
  real("draught", &hull_.draught, Causality::parameter, "m", "draught at the CG's station").min(0.01);
  real("lcg_rel_ap", &hull_.lcg_rel_ap, Causality::parameter, "m", "CG forward of the aft perpendicular");
  real("tcg_rel_cl", &tcg_rel_cl_, Causality::parameter, "m", "CG to starboard of the centreline");
  real("vcg_rel_bl", &hull_.vcg_rel_bl, Causality::parameter, "m", "CG above the baseline (KG)");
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
  real("wave_min_frequency", &wave_min_frequency_, Causality::parameter, "rad/s",
       "lower end of the frequency grid (all wave systems)")
      .min(1e-3);
  real("wave_max_frequency", &wave_max_frequency_, Causality::parameter, "rad/s",
       "upper end of the frequency grid (all wave systems)")
      .max(20.0);
  // The data files: each read once at initialization, relative to the file that sets it.
  const auto data_file = [this](const std::string& name, std::string* member, const std::string& holds) {
    string(name, member, Causality::parameter, holds + " (relative to the file that sets it)").file_path();
  };
  for (int k = 0; k < ocean::max_wave_systems; ++k) {
    const std::string prefix = k == 0 ? "wave_" : "wave" + std::to_string(k + 1) + "_";
    const std::string system = k == 0 ? "" : " (wave system " + std::to_string(k + 1) + ")";
    WaveSystemVariables& w = wave_systems_[k];
    integer(prefix + "components", &w.components, Causality::parameter, "number of wave components N" + system)
        .range(1, 5000);
    integer(prefix + "spreading", &w.spreading, Causality::parameter,
            "0 long-crested, 1 cos^2, 2 cos-2s (" + prefix + "spreading_s), 3 cos^n (" + prefix + "spreading_n)" + system)
        .range(0, 3);
    integer(prefix + "discretisation", &w.discretisation, Causality::parameter,
            "frequency bins: 0 equal widths, 1 equal energy of the spectrum (one random frequency per bin)" + system)
        .choices({{0, "equal_frequency"}, {1, "equal_energy"}});
    real(k == 0 ? "jonswap_gamma" : prefix + "jonswap_gamma", &w.gamma, Causality::parameter, "",
         "JONSWAP peak enhancement gamma" + system)
        .range(1.0, 10.0);
    real(prefix + "spreading_s", &w.spreading_s, Causality::parameter, "", "cos-2s spreading exponent s" + system)
        .range(0.5, 100.0);
    real(prefix + "spreading_n", &w.spreading_n, Causality::parameter, "", "cos^n spreading exponent n" + system)
        .range(1.0, 100.0);
    data_file(k == 0 ? "spectrum_file" : prefix + "spectrum_file", &w.spectrum_file,
              "CSV omega_rad_s, density_m2s_per_rad for " + prefix + "spectrum 4");
  }
  data_file("wave_series_file", &wave_series_file_, "CSV time_s, elevation_m (even steps) for wave_spectrum 5");
  data_file("directional_spectrum_file", &directional_spectrum_file_,
            "CSV start_s, frequency_hz, from_north_<deg>... (or from_heading_<deg>) in m2/(Hz.deg), one block of rows "
            "per time window, for wave_spectrum 7");
  integer("directional_components_per_cell", &directional_components_per_cell_, Causality::parameter,
          "wave components per cell (frequency x direction) of the directional spectrum, each sqrt(2 E / K)")
      .range(1, 64);
  real("directional_table_heading", &directional_table_heading_, Causality::parameter, "rad",
       "heading the directions of a from_heading_ directional spectrum are measured from (the ship's heading while "
       "the table was measured)")
      .range(-math::two_pi, math::two_pi);
  data_file("rao_file", &rao_file_, "force RAO CSV; empty: the built-in equivalent-box Froude-Krylov table");
  data_file("hydro_database", &hydro_database_file_,
            "hydrodynamic database (own format); empty: the manoeuvring model with rao_file; set: Cummins' equation "
            "with its A(inf), fluid memory, restoring, excitation and drift");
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

  // ---- declared state beyond the variables: the environment (targets, ramps) and what the loads carry from one
  // macro step to the next; the RAO coefficients are derived from them (on_restore) ----
  environment_.declare_state(
      [this](const std::string& name, auto... member) { state("environment." + name, member...); });
  state("coefficient_heading", &coefficient_heading_);
  state("drift_body", drift_body_, 2);
  state("drift_yaw", &drift_yaw_);
  state("drift_ramp_was_active", &drift_ramp_was_active_);
  state("external_body", external_body_, 6);
  state("wave_anchor", wave_anchor_, 3);
  state("wave_anchor_set", &wave_anchor_set_);
}

}  // namespace marops::models
