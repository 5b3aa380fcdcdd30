#pragma once
// `marops hydro HULL.csv ... --out DB.txt`: the hull's hydrodynamic database (docs/models/hydrodynamics.md, "Hull
// database"), cached by content hash; `--wamit PREFIX` also writes WAMIT .1/.3/.hst, `--plot DIR` draws A, B,
// excitation and RAOs against frequency; `marops hydro --from-wamit PREFIX --out DB.txt` imports a WAMIT-format result.
#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "marops/models/hydro/hull_database.hpp"

namespace marops::app {

void add_hydro_command(CLI::App& app, int& exit_code);

struct HydroOptions {
  std::string hull;                       // offsets CSV
  std::optional<double> draught_m, kg_m;  // default: from the parameters file
  std::optional<double> lcg_rel_ap_m, ap_from_aft_end_m;
  std::string parameters;  // vessel parameter set to scale to (optional)
  std::size_t frequencies = 40;
  double omega_min = 0.2, omega_max = 3.0, heading_step_deg = 10.0;
  int panels = 24;
  double forward_speed_m_s = 0.0;  // --speed: strip theory at this forward speed (0: zero speed, as before)
  // Viscous roll damping (Ikeda), with a parameter set only (it needs the radii of gyration).
  double kinematic_viscosity_m2_s = 1.19e-6;
  double roll_amplitude_deg = 3.0;
};

// The settings the command computes with (the hull read, the targets from the parameter set: draught, displaced
// volume, waterplane area, restoring_heave_pitch, lcg_rel_ap, the AP Lpp aft of the forward end of the design
// waterline, water density, gravity, vcg_rel_bl, radii of gyration; with them the viscous roll damping). Throws
// marops::Error naming file and item.
models::hydro::HullDatabaseSettings hydro_settings(const HydroOptions& options);

// Draws added_mass.svg, damping.svg, excitation.svg and (when the database has them) motion_rao.svg into dir;
// returns the number of files written.
int write_hydro_plots(const models::seakeeping::HydroDatabase& db, const std::string& dir);

}  // namespace marops::app
