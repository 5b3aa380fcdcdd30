#include "cli_hydro.hpp"

#include <chrono>
#include <cmath>
#include <complex>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "cli_common.hpp"
#include "marops/config/json_reader.hpp"
#include "marops/core/math/constants.hpp"
#include "marops/config/scene.hpp"
#include "marops/core/error.hpp"
#include "marops/models/seakeeping/hull_offsets.hpp"
#include "marops/models/seakeeping/hydro_database_io.hpp"
#include "marops/models/seakeeping/wamit_io.hpp"
#include "plot/line_plot.hpp"

namespace marops::app {

namespace sk = models::seakeeping;
namespace hy = models::hydro;

namespace {


bool is_rotation(int dof) { return dof >= 3; }

std::string matrix_unit(int i, int j, const char* per) {
  const int rot = (is_rotation(i) ? 1 : 0) + (is_rotation(j) ? 1 : 0);
  const char* mass = rot == 0 ? "kg" : rot == 1 ? "kg m" : "kg m^2";
  return std::string(mass) + per;
}

std::string term(const char* symbol, int i, int j) {
  return std::string(symbol) + std::to_string(i + 1) + std::to_string(j + 1);
}

// The diagonal and the couplings that a port/starboard symmetric hull has: 1-5 (surge-pitch), 2-4, 2-6, 3-5, 4-6.
const std::vector<std::pair<int, int>>& plotted_terms() {
  static const std::vector<std::pair<int, int>> terms = {{0, 0}, {1, 1}, {2, 2}, {3, 3}, {4, 4},
                                                         {5, 5}, {1, 3}, {1, 5}, {2, 4}, {3, 5}};
  return terms;
}

// Up to six headings: 0, 45, 90, 135, 180 deg (those the database has), else every n-th.
std::vector<std::size_t> plotted_headings(const sk::HydroDatabase& db) {
  std::vector<std::size_t> out;
  for (double want : {0.0, 45.0, 90.0, 135.0, 180.0, 270.0}) {
    for (std::size_t h = 0; h < db.heading_count(); ++h) {
      if (std::abs(db.headings_rad[h] * 180.0 / math::pi - want) < 1e-6) out.push_back(h);
    }
  }
  if (out.size() < 2) {
    out.clear();
    const std::size_t step = std::max<std::size_t>(1, db.heading_count() / 6);
    for (std::size_t h = 0; h < db.heading_count(); h += step) out.push_back(h);
  }
  return out;
}

std::string heading_name(double rad) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g deg", rad * 180.0 / math::pi);
  return buf;
}

std::vector<plot::LinePanel> matrix_panels(const sk::HydroDatabase& db, bool damping) {
  std::vector<plot::LinePanel> panels;
  for (const auto& [i, j] : plotted_terms()) {
    plot::LinePanel p;
    const char* symbol = damping ? "B" : "A";
    p.title = term(symbol, i, j) + " (" + sk::dof_name(i) + "-" + sk::dof_name(j) + ")";
    p.y_label = term(symbol, i, j) + " [" + matrix_unit(i, j, damping ? "/s" : "") + "]";
    plot::LineSeries s{term(symbol, i, j) + "(w)", db.frequencies_rad_s, {}, false};
    for (std::size_t f = 0; f < db.frequency_count(); ++f)
      s.y.push_back((damping ? db.damping : db.added_mass)[f](i, j));
    p.series.push_back(s);
    if (!damping && db.added_mass_infinite) {
      const double a = (*db.added_mass_infinite)(i, j);
      p.series.push_back({"A(inf)", {db.frequencies_rad_s.front(), db.frequencies_rad_s.back()}, {a, a}, true});
    }
    panels.push_back(p);
  }
  return panels;
}

std::vector<plot::LinePanel> vector_panels(const sk::HydroDatabase& db, const std::vector<sk::Vector6cd>& values,
                                           bool rao) {
  std::vector<plot::LinePanel> panels;
  for (int d = 0; d < 6; ++d) {
    plot::LinePanel p;
    p.title = std::string(rao ? "motion RAO " : "excitation ") + sk::dof_name(d) + " |" + (rao ? "x" : "X") +
              std::to_string(d + 1) + "|";
    const char* unit = rao ? (is_rotation(d) ? "deg/m" : "m/m") : (is_rotation(d) ? "N m/m" : "N/m");
    p.y_label = std::string("|") + (rao ? "x" : "X") + std::to_string(d + 1) + "| [" + unit + "]";
    double largest = 0.0;
    for (std::size_t h : plotted_headings(db)) {
      plot::LineSeries s{heading_name(db.headings_rad[h]), db.frequencies_rad_s, {}, false};
      for (std::size_t f = 0; f < db.frequency_count(); ++f) {
        const double scale = rao && is_rotation(d) ? 180.0 / math::pi : 1.0;
        s.y.push_back(std::abs(values[db.at(h, f)](d)) * scale);
        largest = std::max(largest, s.y.back());
      }
      p.series.push_back(s);
    }
    if (largest > 0.0) panels.push_back(p);  // strip theory has no surge: leave an all-zero row out
  }
  return panels;
}

double number_at(const config::JsonReader& params, const char* key) { return params.at(key).number(); }

void write_database_files(const sk::HydroDatabase& db, const std::string& out, const std::string& wamit,
                          const std::string& plot_dir) {
  if (!out.empty()) sk::write_hydro_database(db, out);
  if (!wamit.empty()) {
    sk::WamitOptions w;
    w.length_scale_m = db.length_reference_m;
    w.water_density_kg_m3 = db.water_density_kg_m3;
    w.gravity_m_s2 = db.gravity_m_s2;
    sk::write_wamit(db, wamit, w);
    std::cout << "wrote " << wamit << ".1, .3, .hst (ULEN " << db.length_reference_m << " m)\n";
  }
  if (!plot_dir.empty()) {
    const int n = write_hydro_plots(db, plot_dir);
    std::cout << "wrote " << n << " plots into " << plot_dir << "\n";
  }
}

}  // namespace

hy::HullDatabaseSettings hydro_settings(const HydroOptions& o) {
  hy::HullDatabaseSettings s;
  s.hull_bytes = sk::read_file_bytes(o.hull, "hull offsets");
  s.hull = sk::parse_hull_offsets_csv(s.hull_bytes, o.hull);
  s.frequencies_rad_s = hy::HullDatabaseSettings::linear_frequencies(o.frequencies, o.omega_min, o.omega_max);
  s.headings_rad = hy::HullDatabaseSettings::headings_every(o.heading_step_deg * math::pi / 180.0);
  s.panels_per_section = o.panels;
  s.forward_speed_m_s = o.forward_speed_m_s;
  if (!o.parameters.empty()) {
    const nlohmann::json json = config::read_json_file(o.parameters);
    const config::JsonReader params = config::JsonReader(json, o.parameters).at("parameters");
    sk::VesselParticulars vessel =
        config::vessel_particulars([&](const std::string& name) { return params.at(name).number(); });
    if (o.lcg_rel_ap_m) vessel.lcg_rel_ap_m = *o.lcg_rel_ap_m;
    // The AP Lpp aft of the forward end of the design waterline (docs/models/hull.md), and the targets.
    const sk::HullPlacement place = sk::place_hull(s.hull, vessel, o.ap_from_aft_end_m);
    s.water_density_kg_m3 = vessel.water_density_kg_m3;
    s.gravity_m_s2 = vessel.gravity_m_s2;
    s.draught_m = o.draught_m.value_or(place.draught_m);
    s.kg_m = o.kg_m.value_or(place.kg_m);
    s.ap_from_aft_end_m = place.ap_from_aft_end_m;
    s.lcg_rel_ap_m = place.lcg_rel_ap_m;
    s.targets = place.targets;
    s.radii_of_gyration_m =
        Eigen::Vector3d(number_at(params, "radius_of_gyration_roll"), number_at(params, "radius_of_gyration_pitch"),
                        number_at(params, "radius_of_gyration_yaw"));
    s.roll_damping = hy::RollDampingSettings{o.kinematic_viscosity_m2_s, o.roll_amplitude_deg * math::pi / 180.0};
  } else {
    if (!o.draught_m || !o.kg_m)
      throw_config("marops hydro: --draught and --kg are required without --scale-to-parameters");
    s.draught_m = *o.draught_m;
    s.kg_m = *o.kg_m;
    s.ap_from_aft_end_m = o.ap_from_aft_end_m.value_or(0.0);
    s.lcg_rel_ap_m = o.lcg_rel_ap_m;
  }
  return s;
}

int write_hydro_plots(const sk::HydroDatabase& db, const std::string& dir) {
  std::filesystem::create_directories(dir);
  const auto path = [&](const char* name) { return (std::filesystem::path(dir) / name).string(); };
  const std::string x_label = "wave frequency w [rad/s]";
  const bool moving = db.forward_speed_m_s != 0.0;
  // At speed A and B are tabulated against the encounter frequency (docs/models/hydro_database.md).
  const std::string radiation_x_label = moving ? "encounter frequency w_e [rad/s]" : x_label;
  std::string tag = db.content_hash.empty() ? "" : "database " + db.content_hash;
  if (moving) {
    char speed[64];
    std::snprintf(speed, sizeof speed, "forward speed %.4g m/s", db.forward_speed_m_s);
    tag += (tag.empty() ? "" : ", ") + std::string(speed);
  }
  if (!tag.empty()) tag = " (" + tag + ")";
  plot::write_line_plot(matrix_panels(db, false), "added mass A(w), body axes about the reference point" + tag,
                        radiation_x_label, path("added_mass.svg"));
  plot::write_line_plot(matrix_panels(db, true), "radiation damping B(w)" + tag, radiation_x_label,
                        path("damping.svg"));
  plot::write_line_plot(vector_panels(db, db.excitation, false),
                        "wave excitation per metre of amplitude, by heading (0 following, 90 to starboard)" + tag,
                        x_label, path("excitation.svg"));
  if (db.motion_rao.empty()) return 3;
  plot::write_line_plot(vector_panels(db, db.motion_rao, true),
                        "motion RAOs (potential flow, no viscous damping), by heading" + tag, x_label,
                        path("motion_rao.svg"));
  return 4;
}

void add_hydro_command(CLI::App& app, int& exit_code) {
  struct Options {
    HydroOptions hydro;
    double draught = NAN, kg = NAN, lcg = NAN, ap = NAN;
    std::string out, wamit, plot, from_wamit;
    double wamit_length = 1.0, rho = 1025.0, g = 9.81;
    std::vector<double> reference_point;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "hydro",
      "Compute a hull's hydrodynamic database by strip theory (cached by content hash), or import WAMIT files");
  cmd->add_option("HULL", o->hydro.hull, "Hull offsets table (CSV, docs/models/hull.md)");
  cmd->add_option("--draught", o->draught, "Draught above the baseline, m (default: the parameter set's)");
  cmd->add_option("--kg", o->kg, "Centre of gravity above the baseline, m (default: the parameter set's vcg_rel_bl)");
  cmd->add_option("--lcg", o->lcg,
                  "Centre of gravity forward of the AP, m (default: the parameter set's lcg_rel_ap, "
                  "without one above the centre of buoyancy)");
  cmd->add_option("--ap", o->ap,
                  "Aft perpendicular forward of the table's x = 0, m (default: Lpp aft of the forward "
                  "end of the waterline with a parameter set, else 0)");
  cmd->add_option("--scale-to-parameters", o->hydro.parameters,
                  "Vessel parameter set (JSON): scale the hull to its volume, waterplane and centres, take mass "
                  "distribution, rho and g from it");
  cmd->add_option("--frequencies", o->hydro.frequencies, "Number of frequencies, equally spaced (default 40)");
  cmd->add_option("--omega-min", o->hydro.omega_min, "Lowest frequency, rad/s (default 0.2)");
  cmd->add_option("--omega-max", o->hydro.omega_max, "Highest frequency, rad/s (default 3)");
  cmd->add_option("--heading-step-deg", o->hydro.heading_step_deg, "Heading step from 0 to 360 deg (default 10)");
  cmd->add_option("--panels", o->hydro.panels, "Panels per half section (default 24)");
  cmd->add_option("--speed", o->hydro.forward_speed_m_s,
                  "Forward speed, m/s (default 0): Salvesen-Tuck-Faltinsen speed terms, A and B at the encounter "
                  "frequency, excitation and RAOs per wave frequency; one speed per database file (no --wamit)");
  cmd->add_option("--viscosity", o->hydro.kinematic_viscosity_m2_s,
                  "With --scale-to-parameters: kinematic viscosity of the water for the viscous roll damping, m^2/s "
                  "(default 1.19e-6, sea water at 15 deg C)");
  cmd->add_option("--roll-amplitude-deg", o->hydro.roll_amplitude_deg,
                  "With --scale-to-parameters: roll amplitude at which the skin friction is linearised (default 3)");
  cmd->add_option("--out", o->out, "Database file to write (the project's format, docs/models/hydro_database.md)")
      ->required();
  cmd->add_option("--wamit", o->wamit, "Also write WAMIT files PREFIX.1, PREFIX.3, PREFIX.hst");
  cmd->add_option("--plot", o->plot, "Draw A, B, excitation and motion RAOs against frequency as SVG into DIR");
  cmd->add_option("--from-wamit", o->from_wamit, "Import PREFIX.1, .3, .hst (WAMIT, Nemoh, Capytaine) instead");
  cmd->add_option("--wamit-length", o->wamit_length, "With --from-wamit: ULEN of the run, m (default 1)");
  cmd->add_option("--rho", o->rho, "With --from-wamit: water density, kg/m^3 (default 1025)");
  cmd->add_option("--g", o->g, "With --from-wamit: gravity, m/s^2 (default 9.81)");
  cmd->add_option("--reference-point", o->reference_point,
                  "With --from-wamit: the WAMIT body origin as x,y,z (m forward of the AP, to starboard, above the "
                  "baseline; default 0,0,0)")
      ->delimiter(',')
      ->expected(3);
  cmd->callback([o, &exit_code] {
    try {
      if (!o->from_wamit.empty()) {
        sk::WamitOptions w;
        w.length_scale_m = o->wamit_length;
        w.water_density_kg_m3 = o->rho;
        w.gravity_m_s2 = o->g;
        sk::HydroDatabase db = sk::read_wamit(o->from_wamit, w);
        if (o->reference_point.size() == 3) {
          db.reference_point_m = Eigen::Vector3d(o->reference_point[0], o->reference_point[1], o->reference_point[2]);
        }
        std::vector<std::string> parts;
        for (const char* ext : {".1", ".3", ".hst"}) parts.push_back(sk::read_file_bytes(o->from_wamit + ext, "WAMIT"));
        char settings[160];
        std::snprintf(settings, sizeof settings, "wamit import ULEN %.17g rho %.17g g %.17g", o->wamit_length, o->rho,
                      o->g);
        parts.emplace_back(settings);
        db.content_hash = sk::content_hash(parts);
        write_database_files(db, o->out, o->wamit, o->plot);
        std::cout << "imported " << o->from_wamit << ".1/.3/.hst: " << db.frequency_count() << " frequencies, "
                  << db.heading_count() << " headings -> " << o->out << " (content hash " << db.content_hash << ")\n";
        exit_code = 0;
        return;
      }
      if (o->hydro.hull.empty()) throw_config("marops hydro: give a HULL offsets file or --from-wamit PREFIX");
      if (!std::isnan(o->draught)) o->hydro.draught_m = o->draught;
      if (!std::isnan(o->kg)) o->hydro.kg_m = o->kg;
      if (!std::isnan(o->lcg)) o->hydro.lcg_rel_ap_m = o->lcg;
      if (!std::isnan(o->ap)) o->hydro.ap_from_aft_end_m = o->ap;
      hy::HullDatabaseSettings settings = hydro_settings(o->hydro);
      const std::string hash = hy::hull_database_hash(settings);
      if (std::filesystem::exists(o->out)) {
        std::optional<sk::HydroDatabase> cached;
        try {
          cached = sk::read_hydro_database(o->out);
        } catch (const Error&) {
          // An unreadable or foreign file is recomputed and overwritten.
        }
        if (cached && cached->content_hash == hash) {
          std::cout << o->out << " is up to date (content hash " << hash << "): reused, not recomputed\n";
          write_database_files(*cached, "", o->wamit, o->plot);
          exit_code = 0;
          return;
        }
      }
      ProgressBar bar(stderr_is_terminal());
      settings.progress = [&bar](std::size_t done, std::size_t total) {
        bar.update(static_cast<double>(done) / static_cast<double>(total));
      };
      const auto start = std::chrono::steady_clock::now();
      const sk::HydroDatabase db = hy::compute_hull_database(settings);
      bar.finish();
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      write_database_files(db, o->out, o->wamit, o->plot);
      std::printf("computed %zu frequencies x %zu headings in %.1f s -> %s (content hash %s)\n", db.frequency_count(),
                  db.heading_count(), seconds, o->out.c_str(), hash.c_str());
      if (db.forward_speed_m_s != 0.0) {
        std::printf("forward speed %.6g m/s (Froude number %.3f on the waterline length %.4g m)\n",
                    db.forward_speed_m_s, db.forward_speed_m_s / std::sqrt(db.gravity_m_s2 * db.length_reference_m),
                    db.length_reference_m);
      }
      if (db.viscous_roll_damping) {
        std::printf("viscous roll damping (Ikeda, zero speed, no bilge keels): friction %.4g N m s, eddy %.4g kg m^2\n",
                    db.viscous_roll_damping->linear_n_m_s, db.viscous_roll_damping->quadratic_kg_m2);
      }
      exit_code = 0;
    } catch (const Error& e) {
      std::cerr << "marops hydro: " << to_string(e.category()) << ": " << e.what() << "\n";
      exit_code = exit_code_for(e);
    } catch (const std::filesystem::filesystem_error& e) {
      std::cerr << "marops hydro: io: " << e.what() << "\n";
      exit_code = 3;
    }
  });
}

}  // namespace marops::app
