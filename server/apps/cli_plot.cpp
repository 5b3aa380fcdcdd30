#include "cli_plot.hpp"

#include <filesystem>
#include <iostream>

#include "cli_common.hpp"
#include "marops/core/error.hpp"
#include "marops/core/numeric_table.hpp"
#include "marops/core/system.hpp"
#include "plot/time_plot.hpp"
#include "plot_events.hpp"
#include "plot_columns.hpp"

namespace marops::app {

namespace fs = std::filesystem;

PlotReport write_svg_plot(const std::string& csv_path, const std::string& svg_path, const PlotRequest& request) {
  NumericTableRules rules;
  rules.header = NumericTableRules::Header::required;
  rules.allow_non_finite = true;  // the recorder writes nan and inf as they are
  const NumericTable table = read_numeric_table(csv_path, rules);
  const auto& header = table.names;
  if (header[0] != "time") throw_config(csv_path + ": the first column must be 'time'");
  const ColumnInfos infos = config::read_column_infos((fs::path(csv_path).parent_path() / "variables.json").string());
  const std::vector<std::string> names(header.begin() + 1, header.end());
  const ColumnSelection chosen = select_columns(names, request.patterns, infos, request.max_panels);
  if (chosen.columns.empty()) {
    std::string hint;
    for (const auto& n : closest_names(request.patterns.empty() ? "" : request.patterns.front(), names)) {
      hint += (hint.empty() ? "" : ", ") + n;
    }
    throw_config(csv_path + ": no column matches the requested patterns" +
                 (chosen.not_outputs_skipped
                      ? " (" + std::to_string(chosen.not_outputs_skipped) +
                            " parameters or inputs matched; a glob plots outputs only, name a column to plot it)"
                      : "") +
                 (hint.empty() ? "" : " (close: " + hint + ")"));
  }
  plot::TimeSeries t;
  t.time = table.column(0);
  for (const std::size_t c : chosen.columns) {
    const auto info = infos.find(names[c]);
    const auto [unit, factor] = display_unit(info == infos.end() ? std::string() : info->second.unit, request.degrees);
    std::vector<double> values = table.column(c + 1);
    if (factor != 1.0) {
      for (double& v : values) v *= factor;
    }
    t.names.push_back(panel_title(names[c], unit));
    t.units.push_back(unit == "1" ? std::string() : unit);
    t.values.push_back(std::move(values));
  }
  if (request.events && !t.time.empty()) t.markers = run_markers(fs::path(csv_path).parent_path().string(), t.time.front());
  PlotReport report;
  report.markers = t.markers.size();
  report.panels = plot::write_time_plot(t, request.title, request.max_panels, svg_path);
  report.matched = chosen.matched;
  report.not_outputs_skipped = chosen.not_outputs_skipped;
  report.units_known = !infos.empty();
  return report;
}

std::string describe_plot(const PlotReport& r) {
  std::string text = std::to_string(r.panels) + " panels";
  if (r.matched > static_cast<std::size_t>(r.panels)) {
    text += "; " + std::to_string(r.matched) + " columns matched, the first " + std::to_string(r.panels) +
            " are drawn: narrow the patterns or raise --max-panels";
  }
  if (r.not_outputs_skipped) {
    text += "; " + std::to_string(r.not_outputs_skipped) + " parameters and inputs left out (a glob plots outputs)";
  }
  if (r.markers) text += "; " + std::to_string(r.markers) + (r.markers == 1 ? " event or command" : " events and commands") + " marked";
  if (!r.units_known) text += "; no variables.json next to the CSV: no units, parameters not told apart";
  return text;
}

void add_plot_command(CLI::App& app, int& exit_code) {
  struct Options {
    std::string csv, out;
    PlotRequest request;
  };
  auto o = std::make_shared<Options>();
  CLI::App* plot = app.add_subcommand("plot", "Plot columns of a results.csv as an SVG (one panel per variable)");
  plot->add_option("RESULTS", o->csv, "results.csv written by marops run (or a server run folder's)")->required();
  plot->add_option("--columns", o->request.patterns,
                   "Columns to plot: names or glob patterns, comma-separated (default: all outputs); a glob plots "
                   "outputs only, a plain name plots that column")
      ->delimiter(',');
  plot->add_option("--max-panels", o->request.max_panels, "Panels at most (the first matching columns)")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000));
  plot->add_flag("--deg", o->request.degrees, "Show angles (rad, rad/s, rad/s2) in degrees");
  plot->add_flag("--no-events", [o](std::int64_t) { o->request.events = false; },
                 "Leave out the vertical lines of the run's events (scenario.json) and commands (commands.jsonl)");
  plot->add_option("--out", o->out, "SVG file to write (default: next to the CSV, plot.svg)");
  plot->callback([o, &exit_code] {
    exit_code = guarded("plot", [&] {
      const std::string out = o->out.empty() ? (fs::path(o->csv).parent_path() / "plot.svg").string() : o->out;
      o->request.title = o->csv;
      const PlotReport report = write_svg_plot(o->csv, out, o->request);
      std::cout << "wrote " << out << " (" << describe_plot(report) << ")\n";
      return 0;
    });
  });
}

}  // namespace marops::app
