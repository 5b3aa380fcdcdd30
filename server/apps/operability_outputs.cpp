#include "operability_outputs.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "marops/core/error.hpp"
#include "operability_report.hpp"
#include "plot/polar_plot.hpp"

namespace marops::app {

namespace fs = std::filesystem;

namespace {

// A value cell: empty when not defined.
void cell(std::ostream& out, double x) {
  out << ",";
  if (std::isfinite(x)) out << x;
}

std::ofstream open_csv(const fs::path& file) {
  std::ofstream csv(file);
  if (!csv) throw Error(ErrorCategory::io, "cannot write '" + file.string() + "'");
  csv << std::setprecision(10);
  return csv;
}

std::string confidence_label(double confidence) {
  std::ostringstream s;
  s << std::setprecision(6) << confidence * 100.0;
  return s.str();
}

// The criteria that do not hold at the bracket's high end: what limits the operation.
std::string limited_by(const Operation& op, const SearchResult& s) {
  const Evaluation* high = s.at_high();
  return high ? failing_criteria(op.criteria, high->verdict) : "";
}

std::size_t runs_of(const SearchResult& s) {
  std::size_t n = 0;
  for (const auto& e : s.evaluations) n += e.verdict.runs;
  return n;
}

void write_table(const Operation& op, const std::vector<PointResult>& results, const fs::path& file) {
  std::ofstream csv = open_csv(file);
  csv << "tp_s,heading_deg,outcome,limiting_hs_m,bracket_low_m,bracket_high_m,hs_seed_half_width_m,runs,failed_runs,"
         "limited_by";
  for (const auto& c : op.criteria) csv << "," << c.name << ".at_low," << c.name << ".at_high";
  csv << "\n";
  for (const auto& r : results) {
    const SearchResult& s = r.search;
    std::size_t failed = 0;
    for (const auto& e : s.evaluations) failed += e.verdict.failed_runs;
    csv << r.point.tp_s << "," << r.point.heading_deg << "," << to_string(s.outcome);
    cell(csv, s.limiting_hs_m);
    cell(csv, s.low_m);
    cell(csv, s.high_m);
    cell(csv, hs_seed_half_width(op.criteria, s));
    csv << "," << runs_of(s) << "," << failed << "," << limited_by(op, s);
    const Evaluation* low = s.at_low();
    const Evaluation* high = s.at_high();
    for (std::size_t c = 0; c < op.criteria.size(); ++c) {
      cell(csv, low ? low->verdict.criteria[c].decided : std::nan(""));
      cell(csv, high ? high->verdict.criteria[c].decided : std::nan(""));
    }
    csv << "\n";
  }
}

void write_evaluations(const Operation& op, const std::vector<PointResult>& results, const fs::path& file) {
  std::ofstream csv = open_csv(file);
  const std::string level = confidence_label(op.confidence);
  csv << "tp_s,heading_deg,hs_m,holds,runs,failed_runs,failing";
  for (const auto& c : op.criteria) csv << "," << c.name << ".mean," << c.name << ".ci" << level << "," << c.name << ".decided";
  csv << "\n";
  for (const auto& r : results) {
    for (const auto& e : r.search.evaluations) {
      csv << r.point.tp_s << "," << r.point.heading_deg << "," << e.hs_m << "," << (e.verdict.holds ? 1 : 0) << ","
          << e.verdict.runs << "," << e.verdict.failed_runs << "," << failing_criteria(op.criteria, e.verdict);
      for (const auto& v : e.verdict.criteria) {
        cell(csv, v.mean);
        cell(csv, v.half_width);
        cell(csv, v.decided);
      }
      csv << "\n";
    }
  }
}

void write_polar(const Operation& op, const std::vector<PointResult>& results, const fs::path& file) {
  std::vector<plot::PolarSeries> series(op.tp_s.size());
  bool outside = false;
  for (std::size_t t = 0; t < op.tp_s.size(); ++t) {
    std::ostringstream name;
    name << "Tp " << op.tp_s[t] << " s";
    series[t].name = name.str();
  }
  for (const auto& r : results) {
    const SearchResult& s = r.search;
    plot::PolarPoint p;
    p.angle_deg = r.point.heading_deg;
    p.radius = s.outcome == SearchOutcome::below_range ? 0.0 : s.limiting_hs_m;
    p.open = s.outcome != SearchOutcome::bracketed;
    outside = outside || p.open;
    series[r.point.tp_index].points.push_back(p);
  }
  plot::write_polar_plot(file.string(), "Limiting Hs against heading: " + fs::path(op.file).filename().string(),
                         "heading [deg] (the value set on the heading variables; 0 at the top, clockwise)",
                         "limiting Hs [m]", "m", op.hs.max_m, series,
                         outside ? "open: outside the Hs search range (at 0: below its minimum)" : "");
}

}  // namespace

std::vector<std::size_t> best_headings(const Operation& op, const std::vector<PointResult>& results) {
  std::vector<std::size_t> best(op.tp_s.size(), results.size());
  for (std::size_t k = 0; k < results.size(); ++k) {
    const auto& r = results[k];
    if (r.search.outcome == SearchOutcome::below_range) continue;
    std::size_t& b = best[r.point.tp_index];
    if (b == results.size() || r.search.limiting_hs_m > results[b].search.limiting_hs_m) b = k;
  }
  return best;
}

void write_operability_outputs(const Operation& op, const std::vector<PointResult>& results, const std::string& out_dir,
                               bool quiet) {
  fs::create_directories(out_dir);
  const fs::path dir(out_dir);
  write_table(op, results, dir / "operability.csv");
  write_evaluations(op, results, dir / "operability_evaluations.csv");
  const auto best = best_headings(op, results);
  {
    std::ofstream csv = open_csv(dir / "best_heading.csv");
    csv << "tp_s,best_heading_deg,limiting_hs_m,outcome\n";
    for (std::size_t t = 0; t < op.tp_s.size(); ++t) {
      csv << op.tp_s[t];
      if (best[t] == results.size()) {
        csv << ",,," << to_string(SearchOutcome::below_range) << "\n";
        continue;
      }
      const auto& r = results[best[t]];
      csv << "," << r.point.heading_deg << "," << r.search.limiting_hs_m << "," << to_string(r.search.outcome) << "\n";
    }
  }
  write_polar(op, results, dir / "operability_polar.svg");
  write_operability_report(op, out_dir);
  if (quiet) return;
  std::cout << "operability: " << results.size() << " points (" << op.tp_s.size() << " Tp x " << op.headings_deg.size()
            << " headings), " << op.seeds.size() << " seeds, decided on the " << to_string(op.decision) << "\n"
            << "     Tp [s]  heading [deg]  limiting Hs [m]  bracket [m]      runs  limited by\n";
  for (const auto& r : results) {
    const SearchResult& s = r.search;
    std::ostringstream hs, bracket;
    hs << std::setprecision(4);
    bracket << std::setprecision(4);
    if (s.outcome == SearchOutcome::below_range) hs << "< " << s.high_m;
    else if (s.outcome == SearchOutcome::above_range) hs << ">= " << s.low_m;
    else hs << s.limiting_hs_m;
    if (s.outcome == SearchOutcome::bracketed) bracket << s.low_m << " - " << s.high_m;
    std::cout << std::setw(11) << r.point.tp_s << std::setw(15) << r.point.heading_deg << std::setw(17) << hs.str() << "  "
              << std::left << std::setw(15) << bracket.str() << std::right << std::setw(6) << runs_of(s) << "  "
              << limited_by(op, s) << "\n";
  }
  std::cout << "  best heading per Tp:\n";
  for (std::size_t t = 0; t < op.tp_s.size(); ++t) {
    std::cout << "    Tp " << op.tp_s[t] << " s: ";
    if (best[t] == results.size()) {
      std::cout << "none (not workable at the range's minimum Hs from any heading)\n";
      continue;
    }
    const auto& r = results[best[t]];
    std::cout << r.point.heading_deg << " deg, limiting Hs " << std::setprecision(4) << r.search.limiting_hs_m << " m"
              << (r.search.outcome == SearchOutcome::above_range ? " (or more: the range's maximum)" : "") << "\n";
  }
  for (const char* f : {"operability.csv", "operability_evaluations.csv", "best_heading.csv", "operability_polar.svg", "report.html"}) {
    std::cout << "  " << (dir / f).string() << "\n";
  }
}

}  // namespace marops::app
