#include "marops/models/vessel/vessel_model.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iterator>
#include <memory>
#include <sstream>
#include <utility>

#include "marops/core/error.hpp"
#include "marops/models/ocean/directional_spectrum.hpp"
#include "marops/models/ocean/measured_waves.hpp"

// Set-up of the vessel model: derived mass, inertia, restoring and damping; the data files; the ocean environment; the
// checks of the environment inputs; the initial state.
namespace marops::models {

ocean::EnvironmentTarget VesselModel::environment_target() const {
  ocean::EnvironmentTarget t = environment_input_;
  for (int k = 0; k < ocean::max_wave_systems; ++k) t.waves[k].kind = static_cast<ocean::WaveKind>(wave_systems_[k].spectrum);
  return t;
}

void VesselModel::initialize_model() {
  wave_anchor_set_ = false;  // the first outputs anchor the wave phases at the initial state
  // Combinations the per-parameter ranges cannot express.
  if (!(wave_max_frequency_ > wave_min_frequency_)) {
    fail_parameter("wave_max_frequency", "must be greater than wave_min_frequency");
  }
  if (hull_.lcg_rel_ap < -loa_ || hull_.lcg_rel_ap > loa_) fail_parameter("lcg_rel_ap", "must lie within the hull length");
  if (hull_.vcg_rel_bl < 0.0) fail_parameter("vcg_rel_bl", "must be >= 0 (above the baseline)");
  if (hull_.displaced_volume > hull_.waterplane_area * hull_.draught * 1.5) {
    fail_parameter("displaced_volume", "is larger than 1.5 x waterplane_area x draught");
  }

  // Mass, inertia, restoring, damping.
  for (int k = 0; k < 3; ++k) inertia_[k] = mass_kg_ * radius_gyration_[k] * radius_gyration_[k];
  for (int d = 0; d < 6; ++d) mass_total_[static_cast<std::size_t>(d)] = (d < 3 ? mass_kg_ : inertia_[d - 3]) + added_mass_[d];
  const double rg = hull_.water_density * hull_.gravity;
  for (double& c : restoring_) c = 0.0;
  restoring_[2] = rg * hull_.waterplane_area;
  restoring_[3] = rg * hull_.displaced_volume * gm_transverse_;
  restoring_[4] = rg * hull_.displaced_volume * gm_longitudinal_;
  // Data files, relative to the scenario's directory.
  auto resolve = [&](const std::string& file) {
    std::filesystem::path p(file);
    if (p.is_relative() && !context().data_directory.empty()) p = std::filesystem::path(context().data_directory) / p;
    return p.string();
  };
  // With a database: its A(inf), C, excitation and fluid memory replace the parameters' (restoring_ and mass_total_
  // then hold its diagonals, which the damping ratios refer to).
  use_database_ = false;
  memory_state_count_ = 0;
  memory_.clear();
  if (!hydro_database_file_.empty()) load_hydro_database(resolve(hydro_database_file_));
  for (int d = 0; d < 6; ++d) damping_linear_total_[d] = linear_damping_[d];
  for (int k = 0; k < 3; ++k) {
    const int d = ratio_dof_index(k);
    damping_linear_total_[d] += 2.0 * damping_ratio_[k] * std::sqrt(restoring_[d] * mass_total_[static_cast<std::size_t>(d)]);
  }
  // The database's viscous roll damping (Ikeda's, from the hull) adds to the parameters' (which then mean extra
  // damping, e.g. of bilge keels).
  quadratic_roll_total_ = quadratic_damping_[2];
  if (use_database_ && database_.viscous_roll_damping) {
    damping_linear_total_[3] += database_.viscous_roll_damping->linear_n_m_s;
    quadratic_roll_total_ += database_.viscous_roll_damping->quadratic_kg_m2;
  }

  if (use_database_) {
    if (!rao_file_.empty()) fail_parameter("rao_file", "must be empty when hydro_database is set (it has the excitation)");
  } else if (!rao_file_.empty()) {
    try {
      rao_ = load_force_rao_csv(resolve(rao_file_));
    } catch (const Error& e) {
      fail_parameter("rao_file", std::string("cannot be used: ") + e.what());
    }
  } else {
    BoxHull hull = hull_;
    hull.restoring_roll = restoring_[3];
    hull.restoring_pitch = restoring_[4];
    rao_ = box_froude_krylov_rao(hull, default_rao_omegas(), default_rao_headings());
  }

  ocean::EnvironmentSettings settings;
  settings.omega_min = wave_min_frequency_;
  settings.omega_max = wave_max_frequency_;
  settings.gravity = hull_.gravity;
  settings.ramp_time_s = environment_ramp_time_;
  settings.gust = static_cast<ocean::GustSpectrum>(wind_gust_spectrum_);
  settings.gust_components = static_cast<int>(wind_gust_components_);
  for (int k = 0; k < ocean::max_wave_systems; ++k) {
    const WaveSystemVariables& v = wave_systems_[k];
    const std::string prefix = k == 0 ? "wave_" : "wave" + std::to_string(k + 1) + "_";
    const std::string file_name = k == 0 ? "spectrum_file" : prefix + "spectrum_file";
    ocean::WaveSystemSettings& w = settings.waves[k];
    w.components = static_cast<int>(v.components);
    w.gamma = v.gamma;
    w.spreading = static_cast<ocean::Spreading>(v.spreading);
    w.spreading_s = v.spreading_s;
    w.spreading_n = v.spreading_n;
    w.discretisation = static_cast<ocean::Discretisation>(v.discretisation);
    if (!v.spectrum_file.empty()) {
      try {
        w.custom_table = ocean::load_spectrum_table(resolve(v.spectrum_file));
      } catch (const Error& e) {
        fail_parameter(file_name, std::string("cannot be used: ") + e.what());
      }
    } else if (v.spectrum == 4) {
      fail_parameter(file_name, "is required when " + prefix + "spectrum is 4 (custom table)");
    }
  }
  if (!directional_spectrum_file_.empty()) {
    ocean::WaveSystemSettings& w = settings.waves[0];
    try {
      w.directional_table = std::make_shared<const ocean::DirectionalSpectrumTable>(
          ocean::read_directional_spectrum(resolve(directional_spectrum_file_)));
    } catch (const Error& e) {
      fail_parameter("directional_spectrum_file", std::string("cannot be used: ") + e.what());
    }
    w.directional.components_per_cell = static_cast<int>(directional_components_per_cell_);
    w.directional.heading_rad = directional_table_heading_;
  } else if (wave_systems_[0].spectrum == static_cast<std::int64_t>(ocean::WaveKind::directional_table)) {
    fail_parameter("directional_spectrum_file", "is required when wave_spectrum is 7 (measured directional spectrum)");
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
                                                     static_cast<std::size_t>(wave_systems_[0].components));
  } else if (wave_systems_[0].spectrum == 5) {
    fail_parameter("wave_series_file", "is required when wave_spectrum is 5 (measured series)");
  }
  resolve_environment_ranges();
  check_environment_inputs();
  environment_.configure(settings, context().seed);
  environment_.start(to_seconds(context().start_time), environment_target());
  // The phase cache of both sets holds as many components as the environment reserved: no allocation while stepping.
  for (int set = 0; set < 2; ++set) {
    const std::size_t capacity = environment_.components(set).capacity();
    phasors_[set].reserve(capacity);
    wave_cos_[set].reserve(capacity);
    wave_sin_[set].reserve(capacity);
  }

  // The coefficients of both sets for every component the environment reserved (all systems).
  for (int set = 0; set < 2; ++set) coefficients_[set].assign(environment_.components(set).capacity() * coefficient_stride, 0.0);
  xdot_scratch_.assign(state_size(), 0.0);

  cg_x_rel_ap_ = hull_.lcg_rel_ap;
  cg_y_rel_cl_ = tcg_rel_cl_;
  cg_z_rel_bl_ = hull_.vcg_rel_bl;
  const double eta0[6] = {initial_north_, initial_east_, initial_down_, initial_roll_, initial_pitch_, initial_heading_};
  compute_external(eta0);
  refresh_wave_coefficients(to_seconds(context().start_time), initial_heading_);
}

namespace {
// The environment inputs in the order of VesselModel::environment_ranges_: the wave systems' (height, period,
// direction, kind) one after the other, then current and wind.
std::string environment_input_name(std::size_t i) {
  static const char* const system_1[] = {"wave_height", "peak_period", "wave_direction", "wave_spectrum"};
  static const char* const system_k[] = {"height", "peak_period", "direction", "spectrum"};
  static const char* const others[] = {"global_cur_vel", "global_cur_dir", "input_global_wind_vel", "input_global_wind_dir"};
  const std::size_t systems = 4 * static_cast<std::size_t>(ocean::max_wave_systems);
  if (i >= systems) return others[i - systems];
  if (i < 4) return system_1[i];
  return "wave" + std::to_string(i / 4 + 1) + "_" + system_k[i % 4];
}
}  // namespace

void VesselModel::resolve_environment_ranges() {
  // The ranges are the inputs' declared min/max (vessel_model.cpp), stated there once; looked up once here so that the
  // check before every step neither searches nor allocates.
  for (std::size_t i = 0; i < environment_ranges_.size(); ++i) {
    environment_ranges_[i] = description().find(environment_input_name(i));
  }
}

void VesselModel::check_environment_inputs() const {
  const ocean::EnvironmentTarget& e = environment_input_;
  double values[environment_input_count];
  std::size_t n = 0;
  for (int k = 0; k < ocean::max_wave_systems; ++k) {
    values[n++] = e.waves[k].hs_m;
    values[n++] = e.waves[k].tp_s;
    values[n++] = e.waves[k].direction_rad;
    values[n++] = static_cast<double>(wave_systems_[k].spectrum);
  }
  for (double v : {e.current_speed, e.current_direction_rad, e.wind_speed, e.wind_direction_rad}) values[n++] = v;
  for (std::size_t i = 0; i < environment_ranges_.size(); ++i) {
    const VariableDescription& d = *environment_ranges_[i];
    const double value = values[i];
    if (std::isfinite(value) && value >= *d.min && value <= *d.max) continue;
    std::ostringstream what;
    what << "must be in [" << *d.min << ", " << *d.max << "]" << (d.unit.empty() ? "" : " " + d.unit) << ", got " << value;
    throw_model(instance_name() + " (VesselModel): input '" + environment_input_name(i) + "' " + what.str());
  }
  // What the ranges cannot say: a measured record is system 1's only.
  for (int k = 1; k < ocean::max_wave_systems; ++k) {
    if (wave_systems_[k].spectrum == static_cast<std::int64_t>(ocean::WaveKind::measured)) {
      throw_model(instance_name() + " (VesselModel): input '" + environment_input_name(4 * static_cast<std::size_t>(k) + 3) +
                  "' must not be 5: a measured series is wave system 1's only (wave_spectrum)");
    }
  }
}

void VesselModel::initial_state(double* x) {
  x[0] = initial_north_;
  x[1] = initial_east_;
  x[2] = initial_down_;
  x[3] = initial_roll_;
  x[4] = initial_pitch_;
  x[5] = initial_heading_;
  for (std::size_t k = 6; k < state_size(); ++k) x[k] = 0.0;
  x[6] = initial_surge_velocity_;
}

}  // namespace marops::models
