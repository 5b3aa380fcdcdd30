#include "cli_plot.hpp"

#include <filesystem>
#include <iostream>

#include "cli_common.hpp"
#include "marops/core/error.hpp"
#include "marops/core/numeric_table.hpp"
#include "marops/core/system.hpp"
#include "plot/time_plot.hpp"

namespace marops::app {

namespace {

plot::TimeSeries read_csv(const std::string& path, const std::vector<std::string>& patterns) {
  NumericTableRules rules;
  rules.header = NumericTableRules::Header::required;
  rules.allow_non_finite = true;  // the recorder writes nan and inf as they are
  const NumericTable table = read_numeric_table(path, rules);
  const auto& header = table.names;
  if (header[0] != "time") throw_config(path + ": the first column must be 'time'");
  std::vector<std::size_t> chosen;
  for (std::size_t c = 1; c < header.size(); ++c) {
    bool take = patterns.empty();
    for (const auto& p : patterns) take = take || glob_match(p, header[c]);
    if (take) chosen.push_back(c);
  }
  if (chosen.empty()) {
    std::vector<std::string> names(header.begin() + 1, header.end());
    std::string hint;
    for (const auto& n : closest_names(patterns.empty() ? "" : patterns.front(), names)) hint += (hint.empty() ? "" : ", ") + n;
    throw_config(path + ": no column matches the requested patterns" + (hint.empty() ? "" : " (close: " + hint + ")"));
  }
  plot::TimeSeries t;
  t.time = table.column(0);
  for (auto c : chosen) {
    t.names.push_back(header[c]);
    t.values.push_back(table.column(c));
  }
  return t;
}

}  // namespace

int write_svg_plot(const std::string& csv_path, const std::vector<std::string>& patterns, const std::string& svg_path,
                   const std::string& title, int max_panels) {
  return plot::write_time_plot(read_csv(csv_path, patterns), title, max_panels, svg_path);
}

void add_plot_command(CLI::App& app, int& exit_code) {
  struct Options {
    std::string csv, out;
    std::vector<std::string> columns;
  };
  auto o = std::make_shared<Options>();
  CLI::App* plot = app.add_subcommand("plot", "Plot columns of a results.csv as an SVG (one panel per variable)");
  plot->add_option("RESULTS", o->csv, "results.csv written by marops run (or a server run folder's)")->required();
  plot->add_option("--columns", o->columns, "Columns to plot: names or glob patterns, comma-separated (default: all, up to 16)")
      ->delimiter(',');
  plot->add_option("--out", o->out, "SVG file to write (default: next to the CSV, plot.svg)");
  plot->callback([o, &exit_code] {
    try {
      const std::string out = o->out.empty() ? (std::filesystem::path(o->csv).parent_path() / "plot.svg").string() : o->out;
      const int n = write_svg_plot(o->csv, o->columns, out, o->csv);
      std::cout << "wrote " << out << " (" << n << " panels)\n";
      exit_code = 0;
    } catch (const Error& e) {
      std::cerr << "marops plot: " << to_string(e.category()) << ": " << e.what() << "\n";
      exit_code = exit_code_for(e);
    }
  });
}

}  // namespace marops::app
