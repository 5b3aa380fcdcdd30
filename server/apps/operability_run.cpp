#include "operability_run.hpp"

#include <algorithm>
#include <atomic>
#include <iomanip>
#include <mutex>
#include <sstream>
#include <thread>

#include "marops/config/scenario.hpp"
#include "marops/core/error.hpp"
#include "marops/models/register.hpp"
#include "sweep_design.hpp"
#include "sweep_run.hpp"
#include "sweep_statistics.hpp"

namespace marops::app {

namespace {

constexpr double rad_per_deg = 3.14159265358979323846 / 180.0;

std::string number_text(double x) {
  std::ostringstream s;
  s << std::setprecision(17) << x;
  return s.str();
}

// One statistics entry per criterion variable (in the order first named), with the quantiles and levels its criteria
// read; internal labels "qK" and "LK" name their columns.
struct StatisticsPlan {
  std::vector<StatisticSpec> specs;
  std::vector<std::size_t> spec_of;      // per criterion
  std::vector<std::string> column_of;    // per criterion: its column in statistic_columns(specs[spec_of])
};

StatisticsPlan plan_statistics(const Operation& op) {
  StatisticsPlan plan;
  for (const Criterion& c : op.criteria) {
    std::size_t k = 0;
    while (k < plan.specs.size() && plan.specs[k].variable != c.variable) ++k;
    if (k == plan.specs.size()) {
      StatisticSpec spec;
      spec.variable = c.variable;
      spec.extended = true;
      plan.specs.push_back(spec);
    }
    StatisticSpec& spec = plan.specs[k];
    std::string column = c.statistic;
    if (c.statistic == "quantile") {
      column = "q" + std::to_string(spec.quantiles.size());
      spec.quantiles.push_back(*c.quantile);
      spec.quantile_labels.push_back(column);
    } else if (c.statistic == "exceed" || c.statistic == "up_rate_above") {
      const std::string label = "L" + std::to_string(spec.limits.size());
      spec.limits.push_back(*c.level);
      spec.limit_labels.push_back(label);
      column = (c.statistic == "exceed" ? "exceed_" : "up_rate_") + label;
    } else if (c.statistic == "mpm") {
      spec.duration_s = c.mpm_duration_s;  // the reader makes the mpm criteria of one variable agree
    }
    plan.spec_of.push_back(k);
    plan.column_of.push_back(column);
  }
  return plan;
}

// Where each criterion's statistic is in a case's values.
std::vector<std::size_t> value_index(const Operation& op, const StatisticsPlan& plan, const SweepLayout& layout) {
  std::vector<std::size_t> offset(plan.specs.size(), 0), count(plan.specs.size(), 0);
  for (std::size_t v = 0, at = 0; v < layout.variables.size(); ++v) {
    offset[layout.spec[v]] = at;
    ++count[layout.spec[v]];
    at += statistic_columns(plan.specs[layout.spec[v]]).size();
  }
  std::vector<std::size_t> index;
  for (std::size_t c = 0; c < op.criteria.size(); ++c) {
    const std::size_t k = plan.spec_of[c];
    if (count[k] != 1) throw_config(op.criteria[c].where + ": expected one variable, '" + op.criteria[c].variable + "' names " + std::to_string(count[k]));
    const auto columns = statistic_columns(plan.specs[k]);
    const auto it = std::find(columns.begin(), columns.end(), plan.column_of[c]);
    index.push_back(offset[k] + std::size_t(it - columns.begin()));
  }
  return index;
}

// Resolves every criterion variable in the scenario, so that an unknown name is named by its criterion.
void check_criterion_variables(const Operation& op, const Sweep& sweep, const SweepDesign& design) {
  Scenario s = load_scenario(sweep.scenario, models::builtin_registry(), case_overrides(sweep, design, design.cases.front()));
  for (const Criterion& c : op.criteria) {
    try {
      s.execution->system().resolve(c.variable);
    } catch (const Error& e) {
      throw Error(ErrorCategory::config, c.where + "/variable: " + e.what());
    }
  }
}

}  // namespace

std::vector<GridPoint> operability_grid(const Operation& op) {
  std::vector<GridPoint> grid;
  for (std::size_t t = 0; t < op.tp_s.size(); ++t) {
    for (std::size_t h = 0; h < op.headings_deg.size(); ++h) grid.push_back({t, h, op.tp_s[t], op.headings_deg[h]});
  }
  return grid;
}

Sweep evaluation_sweep(const Operation& op, const GridPoint& point, double hs_m) {
  Sweep s;
  static_cast<CampaignRuns&>(s) = op;  // the scenario, its overrides, the window, the fixed values and the seeds
  s.statistics = plan_statistics(op).specs;
  const auto set_all = [&](const std::vector<std::string>& variables, const std::vector<std::string>& origins, double value) {
    for (std::size_t k = 0; k < variables.size(); ++k) s.fixed_sets.emplace_back(variables[k], number_text(value), origins[k]);
  };
  set_all(op.hs_variables, op.hs_origins, hs_m);
  set_all(op.tp_variables, op.tp_origins, point.tp_s);
  set_all(op.heading_variables, op.heading_origins, point.heading_deg * rad_per_deg);
  return s;
}

std::vector<PointResult> run_operability(const Operation& op, int jobs, const OperabilityProgress& progress) {
  const std::vector<GridPoint> grid = operability_grid(op);
  const StatisticsPlan plan = plan_statistics(op);
  SweepLayout layout;  // the same for every evaluation: the scenario and its statistics entries do not change
  {
    const Sweep first = evaluation_sweep(op, grid.front(), op.hs.min_m);
    const SweepDesign design = design_sweep(first);
    check_criterion_variables(op, first, design);
    layout = check_sweep(first, design);
  }
  const std::vector<std::size_t> index = value_index(op, plan, layout);
  const std::size_t point_workers = std::min<std::size_t>(std::max(1, jobs), grid.size());
  const std::size_t seed_jobs = std::max<std::size_t>(1, std::size_t(std::max(1, jobs)) / point_workers);
  std::mutex report;

  const auto evaluate = [&](const GridPoint& point, double hs) {
    const Sweep sweep = evaluation_sweep(op, point, hs);
    const SweepDesign design = design_sweep(sweep);
    std::vector<CaseResult> runs(design.cases.size());
    std::atomic<std::size_t> next{0};
    const auto worker = [&] {
      for (std::size_t c = next++; c < runs.size(); c = next++) runs[c] = run_case(sweep, design, layout, c, "");
    };
    std::vector<std::thread> pool;
    for (std::size_t j = 1; j < std::min(seed_jobs, runs.size()); ++j) pool.emplace_back(worker);
    worker();
    for (auto& t : pool) t.join();
    std::vector<std::vector<double>> values(op.criteria.size());
    std::size_t failed = 0;
    std::string failure;
    for (const auto& r : runs) {
      if (!r.error.empty()) {
        if (failed++ == 0) failure = r.error;
        continue;
      }
      for (std::size_t c = 0; c < op.criteria.size(); ++c) values[c].push_back(r.values[index[c]]);
    }
    Verdict v = judge(op.criteria, values, failed, op.decision, op.confidence);
    v.failure = failure;
    return v;
  };

  std::vector<PointResult> results(grid.size());
  std::atomic<std::size_t> next{0}, finished{0};
  const auto worker = [&] {
    for (std::size_t p = next++; p < grid.size(); p = next++) {
      const GridPoint& point = grid[p];
      results[p].point = point;
      results[p].search = find_limiting_hs(op.hs, [&](double hs) {
        Verdict v = evaluate(point, hs);
        if (progress.evaluated) {
          std::lock_guard<std::mutex> lock(report);
          progress.evaluated(point, Evaluation{hs, v});
        }
        return v;
      });
      const std::size_t done = ++finished;
      if (progress.finished) {
        std::lock_guard<std::mutex> lock(report);
        progress.finished(results[p], done, grid.size());
      }
    }
  };
  std::vector<std::thread> pool;
  for (std::size_t j = 1; j < point_workers; ++j) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  return results;
}

}  // namespace marops::app
