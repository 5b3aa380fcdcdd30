#include "operability_file.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "cli_common.hpp"
#include "marops/config/json_reader.hpp"
#include "marops/core/error.hpp"
#include "marops/core/time.hpp"

namespace marops::app {

namespace fs = std::filesystem;

const std::vector<std::string> criterion_statistics = {"mean", "std",     "min",         "p25",    "median",
                                                       "p75",  "max",     "quantile",    "up_rate", "significant",
                                                       "mpm",  "exceed",  "up_rate_above"};

namespace {

using Reader = config::OrderedJsonReader;
constexpr auto out_of_range = config::JsonProblem::out_of_range;

std::string statistic_list() {
  std::string list;
  for (std::size_t k = 0; k < criterion_statistics.size(); ++k) {
    list += (k == 0 ? "" : k + 1 == criterion_statistics.size() ? " or " : ", ") + criterion_statistics[k];
  }
  return list;
}

// A name used in the CSV files: letters, digits, '_', '.', '-' and '[]' (no comma, quote, space or ';').
bool plain_name(const std::string& name) {
  if (name.empty()) return false;
  return std::all_of(name.begin(), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '-' || c == '[' || c == ']';
  });
}

// A non-empty array of distinct numbers, each checked by check (which names what it expects).
template <class Check>
std::vector<double> distinct_numbers(const Reader& r, const std::string& what, Check check) {
  r.require_array();
  if (r.size() == 0 || r.size() > max_operability_grid) {
    r.expected("a non-empty array of at most " + std::to_string(max_operability_grid) + " " + what, out_of_range);
  }
  std::vector<double> values;
  for (const auto& x : r.elements()) {
    const double v = check(x);
    if (std::find(values.begin(), values.end(), v) != values.end()) x.expected("a value not given before", out_of_range);
    values.push_back(v);
  }
  return values;
}

void read_variables(const Reader& r, std::vector<std::string>& variables, std::vector<std::string>& origins) {
  variables = r.strings("a variable name");
  if (variables.empty()) r.expected("a non-empty array of variable names", out_of_range);
  for (std::size_t k = 0; k < variables.size(); ++k) origins.push_back(r.at(k).where());
}

Criterion read_criterion(const Reader& c) {
  c.allow_keys({"name", "variable", "statistic", "quantile", "level", "duration_s", "at_most", "at_least", "scale",
                "description"});
  Criterion k;
  k.where = c.where();
  const auto name = c.at("name");
  k.name = name.string("a criterion name");
  if (!plain_name(k.name)) name.expected("a name of letters, digits, '_', '.', '-', '[' and ']'", out_of_range);
  k.variable = c.at("variable").string("a variable name (one, not a pattern)");
  if (k.variable.find_first_of("*?") != std::string::npos) {
    c.at("variable").expected("one variable name, not a pattern", out_of_range);
  }
  const auto statistic = c.at("statistic");
  k.statistic = statistic.string(statistic_list());
  if (std::find(criterion_statistics.begin(), criterion_statistics.end(), k.statistic) == criterion_statistics.end()) {
    statistic.expected(statistic_list(), out_of_range);
  }
  if (const auto s = c.find("scale")) {
    k.scale = s->number("a scale (a number != 0, e.g. 0.017453292519943295 for degrees)");
    if (k.scale == 0) s->expected("a scale != 0", out_of_range);
  }
  const bool with_level = k.statistic == "exceed" || k.statistic == "up_rate_above";
  // Limits of a fraction or a rate are not in the variable's unit: the scale applies to the level alone.
  const bool limit_scaled = !with_level && k.statistic != "up_rate";
  const auto only_for = [&](const char* key, bool allowed, const std::string& which) {
    const auto r = c.find(key);
    if (r && !allowed) r->fail(std::string("'") + key + "' is only for the statistic " + which + ", not " + k.statistic);
    if (!r && allowed) c.at(key);  // the missing-key error
    return r;
  };
  if (const auto q = only_for("quantile", k.statistic == "quantile", "quantile")) {
    k.quantile = q->number("a fraction from 0 to 1");
    if (*k.quantile < 0 || *k.quantile > 1) q->expected("a fraction from 0 to 1", out_of_range);
  }
  if (const auto l = only_for("level", with_level, "exceed or up_rate_above")) {
    k.level = l->number("a level (a number, in the variable's unit times the scale)") * k.scale;
    if (!std::isfinite(*k.level)) l->expected("a level whose value times the scale is finite", out_of_range);
  }
  if (const auto d = c.find("duration_s")) {
    if (k.statistic != "mpm") d->fail("'duration_s' is only for the statistic mpm, not " + k.statistic);
    const std::string seconds = seconds_expectation();
    k.mpm_duration_s = d->positive(seconds);
    if (*k.mpm_duration_s > max_seconds) d->expected(seconds, out_of_range);
  }
  const auto most = c.find("at_most"), least = c.find("at_least");
  if (most.has_value() == least.has_value()) {
    c.expected("a criterion with exactly one of at_most and at_least", out_of_range);
  }
  k.at_most = most.has_value();
  const Reader& limit = most ? *most : *least;
  const std::string what = limit_scaled ? "a limit (a number, in the variable's unit times the scale)"
                         : k.statistic == "exceed" ? "a limit on the fraction of time above the level (0 to 1)"
                                                   : "a limit on the rate (a number of crossings per second, >= 0)";
  k.limit = limit.number(what);
  if (k.statistic == "exceed" && (k.limit < 0 || k.limit > 1)) limit.expected(what, out_of_range);
  if ((k.statistic == "up_rate" || k.statistic == "up_rate_above") && k.limit < 0) limit.expected(what, out_of_range);
  if (limit_scaled) {
    k.limit *= k.scale;
    if (!std::isfinite(k.limit)) limit.expected("a limit whose value times the scale is finite", out_of_range);
    if (k.scale < 0) k.at_most = !k.at_most;  // a negative scale turns "at most" into "at least"
  }
  return k;
}

HsRange read_hs_range(const Reader& r) {
  r.allow_keys({"min_m", "max_m", "tolerance_m"});
  HsRange hs;
  hs.min_m = r.at("min_m").non_negative("a significant wave height >= 0 m");
  hs.max_m = r.at("max_m").number("a significant wave height above min_m");
  if (!(hs.max_m > hs.min_m)) r.at("max_m").expected("a significant wave height above min_m (" + r.at("min_m").json().dump() + ")", out_of_range);
  const auto tol = r.at("tolerance_m");
  hs.tolerance_m = tol.positive("a positive tolerance in m");
  if (!(hs.tolerance_m < hs.max_m - hs.min_m)) {
    std::ostringstream what;
    what << "a positive tolerance below the range's width (" << hs.max_m - hs.min_m << " m)";
    tol.expected(what.str(), out_of_range);
  }
  return hs;
}

Operation read_operation_document(const nlohmann::ordered_json& document, const std::string& path) {
  const Reader root(document, path);
  root.allow_keys({"description", "scenario", "duration_s", "base_step_s", "statistics_from_s", "set", "sea_state",
                   "grid", "seeds", "confidence", "decide_on", "hs_search", "criteria"});
  Operation op;
  op.file = path;
  op.scenario = (fs::path(path).parent_path() / root.at("scenario").string("the scenario file (a string, relative to this file)")).string();
  const std::string seconds = seconds_expectation();
  for (const auto& [key, target] : {std::pair{"duration_s", &op.duration_s}, std::pair{"base_step_s", &op.base_step_s}}) {
    if (const auto d = root.find(key)) {
      *target = d->positive(seconds);
      if (**target > max_seconds) d->expected(seconds, out_of_range);
    }
  }
  op.statistics_from_where = root.where() + " (statistics_from_s, default 0)";
  if (const auto from = root.find("statistics_from_s")) {
    op.statistics_from_s = from->non_negative("a number of seconds >= 0");
    op.statistics_from_where = from->where();
  }
  if (const auto set = root.find("set")) op.fixed_sets = read_fixed_sets(*set);

  const auto sea = root.at("sea_state");
  sea.allow_keys({"hs", "tp", "heading"});
  read_variables(sea.at("hs"), op.hs_variables, op.hs_origins);
  read_variables(sea.at("tp"), op.tp_variables, op.tp_origins);
  read_variables(sea.at("heading"), op.heading_variables, op.heading_origins);

  const auto grid = root.at("grid");
  grid.allow_keys({"tp_s", "headings_deg"});
  op.tp_s = distinct_numbers(grid.at("tp_s"), "peak periods (s)", [](const Reader& x) {
    return x.positive("a peak period in s (> 0)");
  });
  op.headings_deg = distinct_numbers(grid.at("headings_deg"), "headings (degrees)", [](const Reader& x) {
    const double deg = x.number("a heading in degrees");
    if (std::fabs(deg) > 3600) x.expected("a heading in degrees from -3600 to 3600", out_of_range);
    return deg;
  });

  const auto seeds = root.at("seeds");
  op.seeds = read_seeds(seeds);
  if (const auto c = root.find("confidence")) {
    op.confidence = c->number("a confidence level between 0 and 1 (e.g. 0.95)");
    if (!(op.confidence > 0 && op.confidence < 1)) c->expected("a confidence level between 0 and 1 (e.g. 0.95)", out_of_range);
  }
  if (const auto d = root.find("decide_on")) {
    const std::string text = d->string("mean or confidence_bound");
    if (text == "mean") op.decision = Decision::mean;
    else if (text == "confidence_bound") op.decision = Decision::confidence_bound;
    else d->expected("mean or confidence_bound", out_of_range);
    if (op.decision == Decision::confidence_bound && op.seeds.size() < 2) {
      seeds.expected("at least 2 seeds for decide_on confidence_bound (one seed has no interval)", out_of_range);
    }
  }
  op.hs = read_hs_range(root.at("hs_search"));

  const auto criteria = root.at("criteria");
  criteria.require_array();
  for (const auto& c : criteria.elements()) {
    Criterion k = read_criterion(c);
    for (const auto& other : op.criteria) {
      if (other.name == k.name) c.at("name").expected("a criterion name not given before", out_of_range);
      // One statistics entry per variable: its mpm criteria share the duration of the most probable maximum.
      if (other.variable == k.variable && k.statistic == "mpm" && other.statistic == "mpm" &&
          other.mpm_duration_s != k.mpm_duration_s) {
        c.expected("the same duration_s as the other mpm criterion on " + k.variable + " (" + other.where + ")",
                   out_of_range);
      }
    }
    op.criteria.push_back(std::move(k));
  }
  if (op.criteria.empty()) criteria.expected("a non-empty array of criteria", out_of_range);
  return op;
}

}  // namespace

Decision decision_from_text(const std::string& text) {
  if (text == "mean") return Decision::mean;
  if (text == "confidence_bound") return Decision::confidence_bound;
  throw_usage("--decide-on: expected mean or confidence_bound, got '" + text + "'");
}

const char* to_string(Decision d) { return d == Decision::mean ? "mean" : "confidence_bound"; }

Operation read_operation(const std::string& path) {
  return read_operation_document(config::read_json_file<nlohmann::ordered_json>(path), path);
}

Operation parse_operation(std::string_view text, const std::string& path) {
  return read_operation_document(config::parse_json<nlohmann::ordered_json>(text, path), path);
}

}  // namespace marops::app
