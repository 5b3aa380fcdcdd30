#include "sweep_file.hpp"

#include <cmath>
#include <filesystem>
#include <sstream>

#include "cli_common.hpp"
#include "marops/config/json_reader.hpp"
#include "marops/core/time.hpp"

namespace marops::app {

namespace fs = std::filesystem;

namespace {

Factor read_factor(const config::OrderedJsonReader& f) {
  Factor factor;
  factor.name = f.at("name").string("a factor name");
  const auto set = f.at("set");
  factor.variables = set.strings("a variable name");
  if (factor.variables.empty()) set.expected("a non-empty array of variable names", config::JsonProblem::out_of_range);
  for (std::size_t k = 0; k < factor.variables.size(); ++k) factor.origins.push_back(set.at(k).where());
  if (const auto scale = f.find("scale")) factor.scale = scale->number();
  const auto levels = f.at("levels");
  if (levels.members().empty()) levels.expected("an object label -> values", config::JsonProblem::out_of_range);
  const std::string one_per_variable = "a number or an array of " + std::to_string(factor.variables.size()) + " numbers";
  for (const auto& [label, values] : levels.members()) {
    std::vector<double> v;
    if (values.json().is_number()) {
      v.assign(factor.variables.size(), values.number());  // one value for every variable of the factor
    } else if (values.json().is_array() && values.size() == factor.variables.size()) {
      for (const auto& x : values.elements()) v.push_back(x.number());
    } else {
      values.expected(one_per_variable);
    }
    for (double& x : v) {
      x *= factor.scale;
      // A finite level times a finite scale can overflow; refused here, where the level is, not as the variable's "inf".
      if (!std::isfinite(x)) {
        std::ostringstream what;
        what << "levels whose values times the scale (" << factor.scale << ") are finite";
        values.expected(what.str(), config::JsonProblem::out_of_range);
      }
    }
    factor.levels.emplace_back(label, v);
  }
  return factor;
}

Sweep read_document(const nlohmann::ordered_json& document, const std::string& path) {
  const config::OrderedJsonReader root(document, path);
  root.allow_keys({"scenario", "duration_s", "statistics_from_s", "statistics", "factors", "set", "description"});
  Sweep s;
  s.file = path;
  s.scenario = (fs::path(path).parent_path() / root.at("scenario").string("the scenario file (a string, relative to this file)")).string();
  const std::string seconds = seconds_expectation();
  if (const auto d = root.find("duration_s")) {
    s.duration_s = d->positive(seconds);
    if (*s.duration_s > max_seconds) d->expected(seconds, config::JsonProblem::out_of_range);
  }
  s.statistics_from_where = root.where() + " (statistics_from_s, default 0)";
  if (const auto from = root.find("statistics_from_s")) {
    s.statistics_from_s = from->non_negative("a number of seconds >= 0");
    s.statistics_from_where = from->where();
  }
  const auto statistics = root.at("statistics");
  s.statistics = statistics.strings("a variable name");
  if (s.statistics.empty()) statistics.expected("a non-empty array of variable names", config::JsonProblem::out_of_range);
  if (const auto set = root.find("set")) {
    for (const auto& [name, v] : set->members()) {
      std::string text;
      if (v.json().is_boolean()) {
        text = v.boolean() ? "true" : "false";
      } else {
        v.number("a number or a boolean");
        text = v.json().dump();
      }
      s.fixed_sets.emplace_back(name, text, v.where());
    }
  }
  const auto factors = root.at("factors");
  for (const auto& f : factors.elements()) s.factors.push_back(read_factor(f));
  if (s.factors.empty()) factors.expected("a non-empty array of factors", config::JsonProblem::out_of_range);
  return s;
}

}  // namespace

// Ordered: the levels of a factor are run (and shown) in the order written.
Sweep read_sweep(const std::string& path) {
  return read_document(config::read_json_file<nlohmann::ordered_json>(path), path);
}

Sweep parse_sweep(std::string_view text, const std::string& path) {
  return read_document(config::parse_json<nlohmann::ordered_json>(text, path), path);
}

}  // namespace marops::app
