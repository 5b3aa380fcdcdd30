#include "sweep_file.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "cli_common.hpp"
#include "marops/config/json_reader.hpp"
#include "marops/core/time.hpp"

namespace marops::app {

namespace fs = std::filesystem;

namespace {

// name, set (a non-empty array of variable names) and the optional scale of a factor or a sampled variable.
void read_target(const config::OrderedJsonReader& r, SweepTarget& target, const std::string& name_expected) {
  target.name = r.at("name").string(name_expected);
  const auto set = r.at("set");
  target.variables = set.strings("a variable name");
  if (target.variables.empty()) set.expected("a non-empty array of variable names", config::JsonProblem::out_of_range);
  for (std::size_t k = 0; k < target.variables.size(); ++k) target.origins.push_back(set.at(k).where());
  if (const auto scale = r.find("scale")) target.scale = scale->number();
}

Factor read_factor(const config::OrderedJsonReader& f) {
  Factor factor;
  read_target(f, factor, "a factor name");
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

// The statistics entries: a name, or an object with quantiles, limits and the duration of the most probable maximum.
StatisticSpec read_statistic(const config::OrderedJsonReader& e) {
  StatisticSpec spec;
  if (e.json().is_string()) {
    spec.variable = e.string("a variable name");
    return spec;
  }
  if (!e.json().is_object()) e.expected("a variable name or an object {\"variable\", \"quantiles\", \"limits\", \"duration_s\"}");
  e.allow_keys({"variable", "quantiles", "limits", "duration_s"});
  spec.extended = true;
  spec.variable = e.at("variable").string("a variable name");
  if (const auto q = e.find("quantiles")) {
    q->require_array();
    for (const auto& x : q->elements()) {
      const double p = x.number("a fraction from 0 to 1");
      if (p < 0 || p > 1) x.expected("a fraction from 0 to 1", config::JsonProblem::out_of_range);
      std::ostringstream label;
      label << "p" << std::setprecision(6) << p * 100.0;
      spec.quantiles.push_back(p);
      spec.quantile_labels.push_back(label.str());
    }
  }
  if (const auto l = e.find("limits")) {
    l->require_array();
    for (const auto& x : l->elements()) {
      spec.limits.push_back(x.number("a limit (a number, in the variable's SI unit)"));
      spec.limit_labels.push_back(x.json().dump());
    }
  }
  if (const auto d = e.find("duration_s")) {
    const std::string seconds = seconds_expectation();
    spec.duration_s = d->positive(seconds);
    if (*spec.duration_s > max_seconds) d->expected(seconds, config::JsonProblem::out_of_range);
  }
  return spec;
}

// The continuous distributions: their two parameters (key, what is expected, whether it must be positive) and whether
// min/max truncate them (uniform's min/max are its parameters; a log-normal's truncation must stay positive).
struct ContinuousForm {
  const char* name;
  Distribution::Kind kind;
  const char* a_key;
  const char* a_expected;
  const char* b_key;
  const char* b_expected;
  bool b_positive, truncated, positive_values;
};
constexpr ContinuousForm continuous_forms[] = {
    {"uniform", Distribution::Kind::uniform, "min", "the lower end (a number)", "max", "the upper end (a number)", false,
     false, false},
    {"normal", Distribution::Kind::normal, "mean", "the mean (a number)", "std", "a positive standard deviation", true,
     true, false},
    {"lognormal", Distribution::Kind::lognormal, "mu", "mu, the mean of ln x (a number)", "sigma",
     "sigma, the positive standard deviation of ln x", true, true, true},
};

Distribution read_distribution(const config::OrderedJsonReader& v) {
  Distribution d;
  const auto kind = v.at("distribution");
  const std::string name = kind.string("uniform, normal, lognormal or discrete");
  const auto above_min = [&] {
    v.at("max").expected("a number above min (" + v.at("min").json().dump() + ")", config::JsonProblem::out_of_range);
  };
  for (const ContinuousForm& f : continuous_forms) {
    if (name != f.name) continue;
    v.allow_keys({"name", "set", "scale", "distribution", f.a_key, f.b_key, "min", "max"});
    d.kind = f.kind;
    d.a = v.at(f.a_key).number(f.a_expected);
    d.b = f.b_positive ? v.at(f.b_key).positive(f.b_expected) : v.at(f.b_key).number(f.b_expected);
    if (!f.truncated) {
      if (!(d.a < d.b)) above_min();
      return d;
    }
    if (const auto lo = v.find("min")) d.lower = lo->number("a lower truncation bound (a number)");
    if (const auto hi = v.find("max")) d.upper = hi->number("an upper truncation bound (a number)");
    if (f.positive_values && d.lower && *d.lower < 0) {
      v.at("min").expected("a lower bound >= 0 (a log-normal value is positive)", config::JsonProblem::out_of_range);
    }
    if (d.lower && d.upper && !(*d.lower < *d.upper)) above_min();
    return d;
  }
  if (name == "discrete") {
    v.allow_keys({"name", "set", "scale", "distribution", "values", "weights"});
    d.kind = Distribution::Kind::discrete;
    const auto values = v.at("values");
    values.require_array();
    for (const auto& x : values.elements()) d.values.push_back(x.number("a value (a number)"));
    if (d.values.empty()) values.expected("a non-empty array of numbers", config::JsonProblem::out_of_range);
    if (const auto w = v.find("weights")) {
      w->require_array();
      if (w->size() != d.values.size()) {
        w->expected("an array of " + std::to_string(d.values.size()) + " weights (one per value)", config::JsonProblem::out_of_range);
      }
      double total = 0;
      for (const auto& x : w->elements()) total += d.weights.emplace_back(x.positive("a positive weight"));
      if (!std::isfinite(total)) w->expected("weights with a finite sum", config::JsonProblem::out_of_range);
      for (double& x : d.weights) x /= total;
    } else {
      d.weights.assign(d.values.size(), 1.0 / double(d.values.size()));
    }
  } else {
    kind.expected("uniform, normal, lognormal or discrete", config::JsonProblem::out_of_range);
  }
  return d;
}

Sampling read_sampling(const config::OrderedJsonReader& r) {
  r.allow_keys({"method", "samples", "variables"});
  Sampling s;
  const auto method = r.at("method");
  const std::string m = method.string("monte_carlo or latin_hypercube");
  if (m == "monte_carlo") s.method = Sampling::Method::monte_carlo;
  else if (m == "latin_hypercube") s.method = Sampling::Method::latin_hypercube;
  else method.expected("monte_carlo or latin_hypercube", config::JsonProblem::out_of_range);
  const auto samples = r.at("samples");
  const std::string count = "a number of samples from 1 to " + std::to_string(max_sweep_samples);
  s.samples = samples.unsigned_integer(count);
  if (s.samples < 1 || s.samples > max_sweep_samples) samples.expected(count, config::JsonProblem::out_of_range);
  const auto variables = r.at("variables");
  variables.require_array();
  for (const auto& v : variables.elements()) {
    SampledVariable sv;
    read_target(v, sv, "a name for the sampled variable");
    sv.distribution = read_distribution(v);
    s.variables.push_back(std::move(sv));
  }
  if (s.variables.empty()) variables.expected("a non-empty array of sampled variables", config::JsonProblem::out_of_range);
  return s;
}

// The index of the factor named by r, or a configuration error listing the factors.
std::size_t factor_named(const config::OrderedJsonReader& r, const std::vector<Factor>& factors) {
  std::string names;
  for (const auto& f : factors) names += (names.empty() ? "" : ", ") + f.name;
  const std::string what = factors.empty() ? "no factor (this sweep has none)" : "the name of a factor (" + names + ")";
  const std::string name = r.string(what);
  for (std::size_t k = 0; k < factors.size(); ++k) {
    if (factors[k].name == name) return k;
  }
  r.expected(what, config::JsonProblem::out_of_range);
  return 0;
}

SweepPlot read_plot(const config::OrderedJsonReader* r, const std::vector<Factor>& factors) {
  SweepPlot p;
  if (r) r->allow_keys({"group_by", "colour_by"});
  const auto group = r ? r->find("group_by") : std::nullopt;
  if (group) p.group_by = factor_named(*group, factors);
  else if (!factors.empty()) p.group_by = 0;
  const auto colours = r ? r->find("colour_by") : std::nullopt;
  if (!colours) {
    for (std::size_t k = 0; k < factors.size(); ++k) {
      if (k != p.group_by) p.colour_by.push_back(k);
    }
    return p;
  }
  colours->require_array();
  for (const auto& c : colours->elements()) {
    const std::size_t k = factor_named(c, factors);
    if (p.group_by == k) c.expected("a factor other than group_by's", config::JsonProblem::out_of_range);
    if (std::find(p.colour_by.begin(), p.colour_by.end(), k) != p.colour_by.end()) {
      c.expected("a factor not named before", config::JsonProblem::out_of_range);
    }
    p.colour_by.push_back(k);
  }
  return p;
}

Sweep read_document(const nlohmann::ordered_json& document, const std::string& path) {
  const config::OrderedJsonReader root(document, path);
  root.allow_keys({"scenario", "duration_s", "statistics_from_s", "statistics", "factors", "sampling", "seeds", "seed",
                   "confidence", "set", "plot", "description"});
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
  statistics.require_array();
  for (const auto& e : statistics.elements()) s.statistics.push_back(read_statistic(e));
  if (s.statistics.empty()) statistics.expected("a non-empty array of variable names", config::JsonProblem::out_of_range);
  if (const auto set = root.find("set")) s.fixed_sets = read_fixed_sets(*set);
  if (const auto sampling = root.find("sampling")) s.sampling = read_sampling(*sampling);
  if (const auto seeds = root.find("seeds")) s.seeds = read_seeds(*seeds);
  if (const auto seed = root.find("seed")) s.seed = seed->unsigned_integer("the sweep's seed (an integer from 0 to 2^64 - 1)");
  if (const auto c = root.find("confidence")) {
    s.confidence = c->number("a confidence level between 0 and 1 (e.g. 0.95)");
    if (!(s.confidence > 0 && s.confidence < 1)) c->expected("a confidence level between 0 and 1 (e.g. 0.95)", config::JsonProblem::out_of_range);
  }
  // Factors are required unless the runs come from sampling or seeds alone.
  const auto factors = (s.sampling || !s.seeds.empty()) ? root.find("factors") : std::optional(root.at("factors"));
  if (factors) {
    factors->require_array();
    for (const auto& f : factors->elements()) s.factors.push_back(read_factor(f));
    if (s.factors.empty()) factors->expected("a non-empty array of factors", config::JsonProblem::out_of_range);
  }
  const auto plot = root.find("plot");
  s.plot = read_plot(plot ? &*plot : nullptr, s.factors);
  return s;
}

}  // namespace

std::vector<std::uint64_t> read_seeds(const config::OrderedJsonReader& r) {
  std::vector<std::uint64_t> seeds;
  const std::string what = "a number of replications from 1 to " + std::to_string(max_sweep_seeds) +
                           " (seeds 0 to N-1) or a non-empty array of distinct seeds (integers >= 0)";
  if (r.json().is_array()) {
    if (r.size() == 0 || r.size() > max_sweep_seeds) r.expected(what, config::JsonProblem::out_of_range);
    for (const auto& x : r.elements()) {
      const std::uint64_t seed = x.unsigned_integer("a seed (an integer from 0 to 2^64 - 1)");
      if (std::find(seeds.begin(), seeds.end(), seed) != seeds.end()) x.expected("a seed not given before", config::JsonProblem::out_of_range);
      seeds.push_back(seed);
    }
    return seeds;
  }
  const std::uint64_t n = r.unsigned_integer(what);
  if (n < 1 || n > max_sweep_seeds) r.expected(what, config::JsonProblem::out_of_range);
  for (std::uint64_t k = 0; k < n; ++k) seeds.push_back(k);
  return seeds;
}

std::vector<ValueOverride> read_fixed_sets(const config::OrderedJsonReader& set) {
  std::vector<ValueOverride> sets;
  for (const auto& [name, v] : set.members()) {
    std::string text;
    if (v.json().is_boolean()) {
      text = v.boolean() ? "true" : "false";
    } else {
      v.number("a number or a boolean");
      text = v.json().dump();
    }
    sets.emplace_back(name, text, v.where());
  }
  return sets;
}

// Ordered: the levels of a factor are run (and shown) in the order written.
Sweep read_sweep(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  if (in) text << in.rdbuf();
  Sweep s = read_document(config::read_json_file<nlohmann::ordered_json>(path), path);
  s.text = text.str();
  return s;
}

Sweep parse_sweep(std::string_view text, const std::string& path) {
  Sweep s = read_document(config::parse_json<nlohmann::ordered_json>(text, path), path);
  s.text = std::string(text);
  return s;
}

}  // namespace marops::app
