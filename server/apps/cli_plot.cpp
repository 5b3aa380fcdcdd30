#include "cli_plot.hpp"

#include <algorithm>
#include <filesystem>
#include <iomanip>
#include <cmath>
#include <fstream>
#include <iostream>
#include <limits>
#include <sstream>

#include "cli_common.hpp"
#include "marops/core/error.hpp"
#include "marops/core/numeric_table.hpp"
#include "marops/core/system.hpp"

namespace marops::app {

namespace {

struct Table {
  std::vector<std::string> columns;     // without "time"
  std::vector<double> time;
  std::vector<std::vector<double>> values;  // [column][row]
};

Table read_csv(const std::string& path, const std::vector<std::string>& patterns) {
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
  Table t;
  t.time = table.column(0);
  for (auto c : chosen) {
    t.columns.push_back(header[c]);
    t.values.push_back(table.column(c));
  }
  return t;
}

// A "nice" tick step (1, 2 or 5 times a power of ten) for about `count` ticks over span.
double tick_step(double span, int count) {
  if (!(span > 0)) return 1.0;
  const double raw = span / count;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / mag;
  return (f < 1.5 ? 1 : f < 3.5 ? 2 : f < 7.5 ? 5 : 10) * mag;
}

std::string fmt(double v) {
  std::ostringstream s;
  s << std::setprecision(4) << (std::fabs(v) < 1e-12 ? 0.0 : v);
  return s.str();
}

std::string escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '&') out += "&amp;";
    else out += c;
  }
  return out;
}

}  // namespace

int write_svg_plot(const std::string& csv_path, const std::vector<std::string>& patterns, const std::string& svg_path,
                   const std::string& title, int max_panels) {
  const Table t = read_csv(csv_path, patterns);
  const int panels = std::min<int>(static_cast<int>(t.columns.size()), max_panels);
  const double width = 960, panel_h = 150, left = 90, right = 20, top = 40, gap = 36;
  const double height = top + panels * (panel_h + gap) + 20;
  const double t0 = t.time.front(), t1 = std::max(t.time.back(), t0 + 1e-9);
  std::ofstream out(svg_path);
  if (!out) throw Error(ErrorCategory::io, "cannot write '" + svg_path + "'");
  out << "<svg xmlns='http://www.w3.org/2000/svg' width='" << width << "' height='" << height
      << "' font-family='sans-serif' font-size='11'>\n<rect width='100%' height='100%' fill='white'/>\n"
      << "<text x='" << left << "' y='22' font-size='15'>" << escape(title) << "</text>\n";
  const double plot_w = width - left - right;
  // Down-sample to at most ~2 points per pixel column to keep the file small.
  const std::size_t stride = std::max<std::size_t>(1, t.time.size() / static_cast<std::size_t>(2 * plot_w));
  for (int p = 0; p < panels; ++p) {
    const auto& v = t.values[p];
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (double x : v) {
      if (std::isfinite(x)) {
        lo = std::min(lo, x);
        hi = std::max(hi, x);
      }
    }
    if (!std::isfinite(lo)) lo = hi = 0;
    if (hi - lo < 1e-12 * std::max(1.0, std::fabs(hi))) {
      lo -= 0.5 * std::max(1e-9, std::fabs(lo));
      hi += 0.5 * std::max(1e-9, std::fabs(hi));
    }
    const double y_top = top + p * (panel_h + gap) + 14;
    auto X = [&](double time) { return left + (time - t0) / (t1 - t0) * plot_w; };
    auto Y = [&](double value) { return y_top + panel_h - (value - lo) / (hi - lo) * panel_h; };
    out << "<text x='" << left << "' y='" << y_top - 4 << "' font-weight='bold'>" << escape(t.columns[p]) << "</text>\n";
    out << "<rect x='" << left << "' y='" << y_top << "' width='" << plot_w << "' height='" << panel_h
        << "' fill='none' stroke='#888'/>\n";
    const double ys = tick_step(hi - lo, 4);
    for (double y = std::ceil(lo / ys) * ys; y <= hi + 1e-12; y += ys) {
      out << "<line x1='" << left << "' x2='" << left + plot_w << "' y1='" << Y(y) << "' y2='" << Y(y)
          << "' stroke='#eee'/><text x='" << left - 6 << "' y='" << Y(y) + 4 << "' text-anchor='end'>" << fmt(y) << "</text>\n";
    }
    const double xs = tick_step(t1 - t0, 8);
    for (double x = std::ceil(t0 / xs) * xs; x <= t1 + 1e-12; x += xs) {
      out << "<text x='" << X(x) << "' y='" << y_top + panel_h + 13 << "' text-anchor='middle'>" << fmt(x) << "</text>\n";
    }
    out << "<polyline fill='none' stroke='#1f5fa8' stroke-width='1.2' points='";
    for (std::size_t i = 0; i < v.size(); i += stride) {
      if (std::isfinite(v[i])) out << X(t.time[i]) << ',' << Y(v[i]) << ' ';
    }
    out << "'/>\n";
  }
  out << "<text x='" << left + plot_w / 2 << "' y='" << height - 4 << "' text-anchor='middle'>time [s]</text>\n</svg>\n";
  return panels;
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
