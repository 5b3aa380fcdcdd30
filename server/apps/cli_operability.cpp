#include "cli_operability.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "campaign_options.hpp"
#include "cli_common.hpp"
#include "operability_file.hpp"
#include "operability_outputs.hpp"
#include "operability_run.hpp"

namespace marops::app {

namespace {

std::string point_text(const GridPoint& p) {
  std::ostringstream s;
  s << "Tp " << p.tp_s << " s, heading " << p.heading_deg << " deg";
  return s.str();
}

int run_study(const std::string& file, const std::string& out_dir, int jobs, bool quiet, const std::string& decide_on) {
  Operation op = read_operation(file);
  if (!decide_on.empty()) {
    op.decision = decision_from_text(decide_on);
    if (op.decision == Decision::confidence_bound && op.seeds.size() < 2) {
      throw_usage("--decide-on confidence_bound: needs at least 2 seeds (" + file + " has 1)");
    }
  }
  // At most 2 + ceil(log2(width / tolerance)) evaluations per point: the progress bar's denominator.
  const double steps = std::ceil(std::log2((op.hs.max_m - op.hs.min_m) / op.hs.tolerance_m));
  const double most = double(op.tp_s.size() * op.headings_deg.size()) * (2.0 + std::max(0.0, steps));
  double evaluations = 0;
  ProgressBar bar(!quiet && stderr_is_terminal());
  OperabilityProgress progress;
  progress.evaluated = [&](const GridPoint& p, const Evaluation& e) {
    bar.update(std::min(1.0, ++evaluations / most));
    if (quiet) return;
    std::cout << "  " << point_text(p) << ": Hs " << std::setprecision(6) << e.hs_m << " m "
              << (e.verdict.holds ? "holds" : "fails (" + failing_criteria(op.criteria, e.verdict) + ")") << "\n"
              << std::flush;
    if (e.verdict.failed_runs > 0) std::cerr << "  a run failed: " << e.verdict.failure << "\n";
  };
  progress.finished = [&](const PointResult& r, std::size_t done, std::size_t total) {
    if (quiet) return;
    std::cout << "[" << done << "/" << total << "] " << point_text(r.point) << ": " << to_string(r.search.outcome)
              << ", limiting Hs " << std::setprecision(6) << r.search.limiting_hs_m << " m\n"
              << std::flush;
  };
  if (!quiet) {
    std::cout << "operability: " << op.tp_s.size() * op.headings_deg.size() << " points x " << op.seeds.size()
              << " seeds, Hs " << op.hs.min_m << " to " << op.hs.max_m << " m to " << op.hs.tolerance_m << " m, " << jobs
              << " jobs\n"
              << std::flush;
  }
  const auto results = run_operability(op, jobs, progress);
  bar.finish();
  write_operability_outputs(op, results, out_dir, quiet);
  std::size_t failed = 0;
  for (const auto& r : results) {
    for (const auto& e : r.search.evaluations) failed += e.verdict.failed_runs;
  }
  if (failed > 0) std::cerr << "marops operability: " << failed << " runs failed (counted as not holding)\n";
  return failed == 0 ? 0 : 1;
}

}  // namespace

void add_operability_command(CLI::App& app, int& exit_code) {
  struct Options : CampaignOptions {
    std::string decide_on;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "operability", "Find an operation's limiting significant wave height per peak period and heading by bisection over "
                     "Hs with replications (docs/campaigns.md, Operability)");
  add_campaign_options(*cmd, *o, "OPERATION", "Operation file (JSON; see docs/campaigns.md)",
                       "Output folder: operability.csv, operability_evaluations.csv, best_heading.csv, "
                       "operability_polar.svg, report.html",
                       "Runs in parallel (default: the number of cores); the results do not depend on it")
      ->required();
  cmd->add_option("--decide-on", o->decide_on, "Compare with the limits the mean over the seeds (mean) or its "
                                               "confidence bound on the limit's side (confidence_bound); default: the "
                                               "file's decide_on, else mean");
  cmd->callback([o, &exit_code] {
    exit_code =
        guarded("operability", [&] { return run_study(o->file, o->out, o->jobs_or_cores(), o->quiet, o->decide_on); });
  });
}

}  // namespace marops::app
