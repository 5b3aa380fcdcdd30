#include "sweep_table.hpp"

#include <cmath>
#include <limits>

#include "marops/config/scenario.hpp"
#include "marops/core/version.hpp"
#include "marops/models/register.hpp"
#include "sweep_statistics.hpp"

namespace marops::app {

namespace {

// The unit and description of a statistic column of a variable of unit `unit` (sweep_statistics.hpp).
std::pair<std::string, std::string> statistic_meaning(const std::string& statistic, const std::string& unit) {
  const auto starts = [&](const char* p) { return statistic.rfind(p, 0) == 0; };
  if (statistic == "mean") return {unit, "mean over the statistics window"};
  if (statistic == "std") return {unit, "standard deviation over the statistics window"};
  if (statistic == "min" || statistic == "max") return {unit, statistic + "imum over the statistics window"};
  if (statistic == "median") return {unit, "median over the statistics window"};
  if (statistic == "up_rate") return {"1/s", "up-crossing rate of the mean"};
  if (statistic == "significant") return {unit, "significant value (mean + 2 standard deviations)"};
  if (statistic == "mpm") return {unit, "most probable maximum (Rayleigh peaks)"};
  if (starts("exceed_")) return {"1", "fraction of the samples above " + statistic.substr(7)};
  if (starts("up_rate_")) return {"1/s", "up-crossing rate of the level " + statistic.substr(8)};
  return {unit, "quantile " + statistic + " over the statistics window"};
}

TableColumn column(std::vector<std::string> path, std::vector<TableAttribute> attributes,
                   decltype(TableColumn::values) values) {
  return TableColumn{std::move(path), std::move(attributes), std::move(values)};
}

}  // namespace

ResultTable sweep_table(const Sweep& sweep, const SweepDesign& design, const SweepLayout& layout,
                        const std::vector<CaseResult>& results) {
  const Scenario s =
      load_scenario(sweep.scenario, models::builtin_registry(), case_overrides(sweep, design, design.cases.front()));
  const System& system = s.execution->system();
  const auto info = [&](const std::string& name) -> const VariableDescription& {
    return system.variable(system.resolve(name));
  };
  const auto text = [](const char* t) { return std::string(t); };
  const auto& cases = design.cases;
  const std::size_t n = cases.size();

  ResultTable t;
  std::int64_t failed = 0;
  for (const auto& r : results) failed += r.error.empty() ? 0 : 1;
  t.attributes = {{"format", std::string("marops.sweep.v1")},
                  {"sweep_file", sweep.file},
                  {"scenario", s.name},
                  {"scenario_file", sweep.scenario},
                  {"marops_version", std::string(version_string)},
                  {"statistics_from_s", sweep.statistics_from_s},
                  {"cases", static_cast<std::int64_t>(n)},
                  {"failed", failed}};
  if (sweep.sampling) t.attributes.push_back({"sampling_seed", sweep.seed});

  std::vector<std::int64_t> index(n);
  for (std::size_t c = 0; c < n; ++c) index[c] = static_cast<std::int64_t>(c);
  t.columns.push_back(column({"case"}, {{"unit", text("1")}, {"description", text("case number (sweep.csv: case)")}}, index));

  for (std::size_t f = 0; f < sweep.factors.size(); ++f) {
    const Factor& factor = sweep.factors[f];
    std::vector<std::string> labels(n);
    for (std::size_t c = 0; c < n; ++c) labels[c] = factor.levels[cases[c].level_index[f]].first;
    std::vector<std::string> units;
    for (const auto& v : factor.variables) units.push_back(info(v).unit);
    t.columns.push_back(column({"factors", factor.name, "level"},
                               {{"name", factor.name},
                                {"description", "level of factor " + factor.name + " (sweep.csv: " + factor.name + ")"},
                                {"variables", factor.variables},
                                {"units", units}},
                               labels));
    for (std::size_t k = 0; k < factor.variables.size(); ++k) {
      std::vector<double> values(n);
      for (std::size_t c = 0; c < n; ++c) values[c] = factor.levels[cases[c].level_index[f]].second[k];
      const auto& v = info(factor.variables[k]);
      t.columns.push_back(column({"factors", factor.name, factor.variables[k]},
                                 {{"name", factor.variables[k]}, {"unit", v.unit},
                                  {"description", "the value factor " + factor.name + " sets: " + v.description},
                                  {"causality", std::string(to_string(v.causality))}},
                                 values));
    }
  }
  if (sweep.sampling) {
    std::vector<std::int64_t> sample(n);
    for (std::size_t c = 0; c < n; ++c) sample[c] = static_cast<std::int64_t>(cases[c].sample);
    t.columns.push_back(
        column({"sample"}, {{"unit", text("1")}, {"description", text("sample number (sweep.csv: sample)")}}, sample));
    const auto& vars = sweep.sampling->variables;
    for (std::size_t k = 0; k < vars.size(); ++k) {
      std::vector<double> values(n);
      for (std::size_t c = 0; c < n; ++c) values[c] = design.samples[cases[c].sample][k];
      std::vector<std::string> units;
      for (const auto& v : vars[k].variables) units.push_back(info(v).unit);
      t.columns.push_back(column({"samples", vars[k].name},
                                 {{"name", vars[k].name},
                                  {"unit", vars[k].scale == 1.0 && !units.empty() ? units.front() : text("")},
                                  {"description", text("sampled value in the sweep file's unit; each variable gets it "
                                                       "times scale")},
                                  {"scale", vars[k].scale},
                                  {"variables", vars[k].variables},
                                  {"units", units}},
                                 values));
    }
  }
  if (!sweep.seeds.empty()) {
    std::vector<std::uint64_t> seed(n);
    for (std::size_t c = 0; c < n; ++c) seed[c] = sweep.seeds[cases[c].seed_index];
    t.columns.push_back(
        column({"seed"}, {{"unit", text("1")}, {"description", text("the case's random seed (sweep.csv: seed)")}}, seed));
  }

  std::size_t k = 0;
  for (std::size_t v = 0; v < layout.variables.size(); ++v) {
    const std::string& name = layout.variables[v];
    const auto& d = info(name);
    for (const auto& statistic : statistic_columns(sweep.statistics[layout.spec[v]])) {
      std::vector<double> values(n, std::numeric_limits<double>::quiet_NaN());
      for (std::size_t c = 0; c < n; ++c) {
        if (results[c].error.empty()) values[c] = results[c].values[k];
      }
      const auto [unit, what] = statistic_meaning(statistic, d.unit);
      t.columns.push_back(column({"statistics", name, statistic},
                                 {{"name", name}, {"statistic", statistic}, {"unit", unit},
                                  {"description", what + " of " + name + " (" + d.description + ")"},
                                  {"causality", std::string(to_string(d.causality))},
                                  {"column", name + "." + statistic}},
                                 values));
      ++k;
    }
  }
  std::vector<std::string> errors(n);
  for (std::size_t c = 0; c < n; ++c) errors[c] = results[c].error.empty() ? "" : "failed: " + results[c].error;
  t.columns.push_back(column({"error"}, {{"description", text("empty, or why the case failed (sweep.csv: error)")}}, errors));
  return t;
}

}  // namespace marops::app
