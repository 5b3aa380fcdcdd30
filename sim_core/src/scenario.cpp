#include "marops/core/scenario.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "marops/core/error.hpp"

namespace marops {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// A JSON value with the file and JSON-pointer path it came from, so every error names both.
class Node {
 public:
  Node(const json& value, std::string file, std::string path) : value_(value), file_(std::move(file)), path_(std::move(path)) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw_config(file_ + ": " + (path_.empty() ? "/" : path_) + ": " + what);
  }
  static std::string kind(const json& v) {
    if (v.is_null()) return "null";
    if (v.is_boolean()) return std::string("boolean ") + (v.get<bool>() ? "true" : "false");
    if (v.is_number()) return "number " + v.dump();
    if (v.is_string()) return "string " + v.dump();
    if (v.is_array()) return "an array";
    return "an object";
  }
  bool has(const char* key) const { return value_.is_object() && value_.contains(key); }
  Node at(const char* key) const {
    if (!value_.is_object()) fail("expected an object, got " + kind(value_));
    if (!value_.contains(key)) fail(std::string("missing required key \"") + key + "\"");
    return Node(value_.at(key), file_, path_ + "/" + key);
  }
  Node at(std::size_t index) const { return Node(value_.at(index), file_, path_ + "/" + std::to_string(index)); }
  Node child(const std::string& key) const { return Node(value_.at(key), file_, path_ + "/" + key); }
  double number(const char* what = "a number") const {
    if (!value_.is_number()) fail(std::string("expected ") + what + ", got " + kind(value_));
    const double v = value_.get<double>();
    if (!std::isfinite(v)) fail("expected a finite number");
    return v;
  }
  double positive(const char* what = "a positive number") const {
    const double v = number(what);
    if (!(v > 0)) fail(std::string("expected ") + what + ", got " + value_.dump());
    return v;
  }
  std::uint64_t unsigned_integer() const {
    if (!value_.is_number_integer() || (value_.is_number_integer() && value_.get<long long>() < 0)) {
      fail("expected a non-negative integer, got " + kind(value_));
    }
    return value_.get<std::uint64_t>();
  }
  std::string string() const {
    if (!value_.is_string()) fail("expected a string, got " + kind(value_));
    return value_.get<std::string>();
  }
  bool boolean() const {
    if (!value_.is_boolean()) fail("expected true or false, got " + kind(value_));
    return value_.get<bool>();
  }
  void require_object() const {
    if (!value_.is_object()) fail("expected an object, got " + kind(value_));
  }
  void require_array() const {
    if (!value_.is_array()) fail("expected an array, got " + kind(value_));
  }
  // Rejects keys not in the allowed list (a typo must not be silently ignored).
  void allow_keys(std::initializer_list<const char*> allowed) const {
    require_object();
    for (const auto& [key, _] : value_.items()) {
      bool ok = false;
      for (const char* a : allowed) ok = ok || key == a;
      if (!ok) {
        std::vector<std::string> names(allowed.begin(), allowed.end());
        const auto close = closest_names(key, names);
        std::string hint;
        for (std::size_t i = 0; i < close.size(); ++i) hint += (i ? ", " : "") + close[i];
        Node(value_.at(key), file_, path_ + "/" + key)
            .fail("unknown key \"" + key + "\"" + (hint.empty() ? "" : " (did you mean: " + hint + "?)"));
      }
    }
  }
  const json& value() const { return value_; }
  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }
  std::string where() const { return file_ + ": " + path_; }

 private:
  const json& value_;
  std::string file_;
  std::string path_;
};

json read_json_file(const std::string& path, const std::string& referenced_from) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw Error(ErrorCategory::io, (referenced_from.empty() ? std::string() : referenced_from + ": ") + "cannot open '" + path + "'");
  }
  std::stringstream buffer;
  buffer << in.rdbuf();
  try {
    return json::parse(buffer.str());
  } catch (const json::parse_error& e) {
    // e.byte is the offset of the error; report line and column.
    const std::string text = buffer.str();
    std::size_t line = 1, column = 1;
    for (std::size_t i = 0; i + 1 < e.byte && i < text.size(); ++i) {
      if (text[i] == '\n') {
        ++line;
        column = 1;
      } else {
        ++column;
      }
    }
    std::string what = e.what();
    const auto pos = what.find("parse error");
    throw_config(path + ":" + std::to_string(line) + ":" + std::to_string(column) + ": invalid JSON: " +
                 (pos == std::string::npos ? what : what.substr(pos)));
  }
}

std::uint64_t mix_seed(std::uint64_t seed, const std::string& name) {
  // FNV-1a of the name, then splitmix64: a stable, platform-independent seed per instance.
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : name) {
    h ^= c;
    h *= 1099511628211ull;
  }
  std::uint64_t z = seed ^ h;
  z += 0x9e3779b97f4a7c15ull;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

time_ns seconds_to_ns(const Node& n, bool allow_zero) {
  const double s = allow_zero ? n.number("a number of seconds") : n.positive("a positive number of seconds");
  if (s < 0) n.fail("expected a non-negative number of seconds");
  return from_seconds(s);
}

// Applies one value (JSON) to variable `name` of component c, before initialization.
void apply_value(Component& c, const std::string& instance, const std::string& name, const Node& value) {
  const auto& d = c.description();
  const VariableDescription* v = d.find(name);
  if (!v) {
    std::vector<std::string> names;
    for (const auto& var : d.variables) {
      if (var.causality == Causality::parameter || var.causality == Causality::input) names.push_back(var.name);
    }
    const auto close = closest_names(name, names);
    std::string hint;
    for (std::size_t i = 0; i < close.size(); ++i) hint += (i ? ", " : "") + close[i];
    value.fail("'" + instance + "' (" + d.type_name + ") has no variable '" + name + "'" +
               (hint.empty() ? "" : " (did you mean: " + hint + "?)"));
  }
  if (v->causality != Causality::parameter && v->causality != Causality::input) {
    value.fail("'" + instance + "." + name + "' is " + to_string(v->causality) + "; only parameters and inputs can be set");
  }
  const value_ref r = v->reference;
  switch (v->type) {
    case VariableType::real: {
      const double x = value.number();
      c.set_real(&r, 1, &x);
      break;
    }
    case VariableType::integer: {
      if (!value.value().is_number_integer()) value.fail("expected an integer for '" + name + "', got " + Node::kind(value.value()));
      const std::int64_t x = value.value().get<std::int64_t>();
      c.set_integer(&r, 1, &x);
      break;
    }
    case VariableType::boolean: {
      const bool x = value.boolean();
      c.set_boolean(&r, 1, &x);
      break;
    }
    case VariableType::string: {
      const std::string x = value.string();
      c.set_string(&r, 1, &x);
      break;
    }
  }
}

// Parameters object: name -> value, or name -> [v1, v2, ...] for name[1]..name[n].
void apply_parameters(Component& c, const std::string& instance, const Node& parameters) {
  parameters.require_object();
  for (const auto& [key, value] : parameters.value().items()) {
    const Node n = parameters.child(key);
    if (value.is_array()) {
      for (std::size_t i = 0; i < value.size(); ++i) {
        apply_value(c, instance, key + "[" + std::to_string(i + 1) + "]", n.at(i));
      }
    } else {
      apply_value(c, instance, key, n);
    }
  }
}

std::vector<std::string> string_list(const Node& n) {
  n.require_array();
  std::vector<std::string> out;
  for (std::size_t i = 0; i < n.value().size(); ++i) out.push_back(n.at(i).string());
  return out;
}

}  // namespace

double parse_value_text(const std::string& text, VariableType type, const std::string& what) {
  switch (type) {
    case VariableType::boolean:
      if (text == "true" || text == "1") return 1.0;
      if (text == "false" || text == "0") return 0.0;
      throw_config(what + ": expected true or false, got '" + text + "'");
    case VariableType::integer:
    case VariableType::real: {
      std::size_t used = 0;
      double v = 0;
      try {
        v = std::stod(text, &used);
      } catch (...) {
        used = 0;
      }
      if (used != text.size() || text.empty() || !std::isfinite(v)) {
        throw_config(what + ": expected a finite number, got '" + text + "'");
      }
      if (type == VariableType::integer && v != std::floor(v)) throw_config(what + ": expected an integer, got '" + text + "'");
      return v;
    }
    case VariableType::string: return 0.0;
  }
  return 0.0;
}

namespace {

// "extends": a scenario may start from another one (relative path) and add to or override it:
//  - top-level scalars (name, description, steps, duration, seed, tolerance) replace the base's;
//  - components with a base instance's name merge into it ("parameters" key by key, other keys replace);
//    other components are appended;
//  - connections and events are appended; recording and operator_inputs replace the base's.
// The base's parameter_set paths are rewritten relative to the extending file. Chains are allowed, cycles are errors.
json resolve_extends(const json& document, const std::string& file, std::vector<std::string>& chain) {
  if (!document.is_object() || !document.contains("extends")) return document;
  const Node root(document, file, "");
  const Node ext = root.at("extends");
  const fs::path base_path = fs::path(file).parent_path() / ext.string();
  const std::string base_file = base_path.lexically_normal().string();
  for (const auto& c : chain) {
    if (c == base_file) ext.fail("'extends' forms a cycle through '" + base_file + "'");
  }
  chain.push_back(base_file);
  json base = resolve_extends(read_json_file(base_file, ext.where()), base_file, chain);
  if (!base.is_object()) ext.fail("the extended scenario is not an object");
  const fs::path base_dir = fs::path(base_file).parent_path();
  const fs::path own_dir = fs::path(file).parent_path();
  if (base.contains("components") && base["components"].is_array()) {
    for (auto& c : base["components"]) {
      if (c.is_object() && c.contains("parameter_set") && c["parameter_set"].is_string()) {
        const fs::path target = (base_dir / c["parameter_set"].get<std::string>()).lexically_normal();
        c["parameter_set"] = target.lexically_relative(own_dir.empty() ? fs::path(".") : own_dir).string();
      }
    }
  }
  json merged = base;
  merged.erase("extends");
  for (const auto& [key, value] : document.items()) {
    if (key == "extends") continue;
    if (key == "components") {
      root.at("components").require_array();
      for (std::size_t i = 0; i < value.size(); ++i) {
        const Node c = root.at("components").at(i);
        c.require_object();
        const std::string name = c.at("name").string();
        bool found = false;
        for (auto& bc : merged["components"]) {
          if (!bc.is_object() || bc.value("name", "") != name) continue;
          found = true;
          for (const auto& [ck, cv] : value[i].items()) {
            if (ck == "parameters" && bc.contains("parameters") && bc["parameters"].is_object() && cv.is_object()) {
              for (const auto& [pk, pv] : cv.items()) bc["parameters"][pk] = pv;
            } else {
              bc[ck] = cv;
            }
          }
        }
        if (!found) merged["components"].push_back(value[i]);
      }
    } else if (key == "connections" || key == "events") {
      root.at(key.c_str()).require_array();
      if (!merged.contains(key)) merged[key] = json::array();
      for (const auto& v : value) merged[key].push_back(v);
    } else {
      merged[key] = value;
    }
  }
  return merged;
}

}  // namespace

nlohmann::json read_scenario_document(const std::string& path) {
  std::vector<std::string> chain{fs::path(path).lexically_normal().string()};
  return resolve_extends(read_json_file(path, ""), path, chain);
}

Scenario load_scenario(const std::string& path, const ComponentRegistry& registry, const ScenarioOverrides& overrides) {
  return load_scenario_json(read_json_file(path, ""), path, registry, overrides);
}

Scenario load_scenario_json(const json& document, const std::string& file, const ComponentRegistry& registry,
                            const ScenarioOverrides& overrides) {
  std::vector<std::string> chain{fs::path(file).lexically_normal().string()};
  const json expanded = resolve_extends(document, file, chain);
  const Node root(expanded, file, "");
  root.allow_keys({"name", "description", "base_step_s", "start_time_s", "duration_s", "seed", "tolerance",
                   "components", "connections", "events", "recording", "operator_inputs", "notes"});
  const fs::path directory = fs::path(file).parent_path();

  Scenario s;
  s.file = file;
  s.name = root.at("name").string();
  if (root.has("description")) s.description = root.at("description").string();
  s.base_step = overrides.base_step_s ? from_seconds(*overrides.base_step_s) : seconds_to_ns(root.at("base_step_s"), false);
  if (s.base_step <= 0) throw_config(file + ": base step must be > 0");
  s.start_time = root.has("start_time_s") ? seconds_to_ns(root.at("start_time_s"), true) : 0;
  s.duration = overrides.duration_s ? from_seconds(*overrides.duration_s)
                                    : (root.has("duration_s") ? seconds_to_ns(root.at("duration_s"), true) : 0);
  if (s.duration < 0) throw_config(file + ": duration must be >= 0");
  s.seed = overrides.seed ? *overrides.seed : (root.has("seed") ? root.at("seed").unsigned_integer() : 0);
  s.tolerance = root.has("tolerance") ? root.at("tolerance").positive() : 1e-6;

  json resolved = expanded;
  resolved["base_step_s"] = to_seconds(s.base_step);
  resolved["duration_s"] = to_seconds(s.duration);
  resolved["seed"] = s.seed;

  // ---- components ----
  auto system = std::make_unique<System>();
  const Node components = root.at("components");
  components.require_array();
  if (components.value().empty()) components.fail("expected at least one component");
  for (std::size_t i = 0; i < components.value().size(); ++i) {
    const Node c = components.at(i);
    // parameter_set_resolved_from: informational, in resolved scenarios written by marops run and serve.
    c.allow_keys({"name", "type", "parameter_set", "parameters", "step_s", "integrator", "description",
                  "parameter_set_resolved_from"});
    const std::string name = c.at("name").string();
    if (system->has_instance(name)) c.at("name").fail("instance '" + name + "' is defined twice");
    const std::string type = c.at("type").string();
    std::unique_ptr<Component> component;
    try {
      component = registry.create(type);
    } catch (const Error& e) {
      c.at("type").fail(e.what());
    }

    int multiple = 1;
    if (c.has("step_s")) {
      const time_ns step = seconds_to_ns(c.at("step_s"), false);
      if (step % s.base_step != 0) {
        c.at("step_s").fail("step " + std::to_string(to_seconds(step)) + " s is not an integer multiple of the base step " +
                            std::to_string(to_seconds(s.base_step)) + " s");
      }
      multiple = static_cast<int>(step / s.base_step);
    }

    SetupContext context;
    context.instance_name = name;
    context.start_time = s.start_time;
    context.stop_time = s.duration > 0 ? s.start_time + s.duration : 0;
    context.tolerance = s.tolerance;
    context.seed = mix_seed(s.seed, name);
    context.data_directory = directory.string();
    if (c.has("integrator")) {
      const Node in = c.at("integrator");
      in.allow_keys({"method", "relative_tolerance", "absolute_tolerance", "max_step_s", "max_steps"});
      context.integrator_overridden = true;
      context.integrator.relative_tolerance = s.tolerance;
      context.integrator.absolute_tolerance = s.tolerance * 1e-2;
      if (in.has("method")) {
        const std::string m = in.at("method").string();
        if (m == "adams") context.integrator.method = IntegratorOptions::Method::adams;
        else if (m == "bdf") context.integrator.method = IntegratorOptions::Method::bdf;
        else in.at("method").fail("expected \"adams\" or \"bdf\", got \"" + m + "\"");
      } else {
        context.integrator_overridden = true;
      }
      if (in.has("relative_tolerance")) context.integrator.relative_tolerance = in.at("relative_tolerance").positive();
      if (in.has("absolute_tolerance")) context.integrator.absolute_tolerance = in.at("absolute_tolerance").positive();
      if (in.has("max_step_s")) context.integrator.max_step_s = in.at("max_step_s").positive();
      if (in.has("max_steps")) context.integrator.max_steps_per_macro = static_cast<long>(in.at("max_steps").unsigned_integer());
    }
    component->setup(context);

    // Parameter set file first, then the scenario's own values override it.
    json merged = json::object();
    if (c.has("parameter_set")) {
      const Node ref = c.at("parameter_set");
      const fs::path set_path = directory / ref.string();
      const json set = read_json_file(set_path.string(), ref.where());
      const Node set_root(set, set_path.string(), "");
      set_root.allow_keys({"description", "source", "parameters", "notes"});
      const Node set_params = set_root.at("parameters");
      apply_parameters(*component, name, set_params);
      merged = set_params.value();
    }
    if (c.has("parameters")) {
      const Node params = c.at("parameters");
      apply_parameters(*component, name, params);
      for (const auto& [k, v] : params.value().items()) merged[k] = v;
    }
    resolved["components"][i]["parameters"] = merged;
    if (c.has("parameter_set")) {
      resolved["components"][i]["parameter_set_resolved_from"] = resolved["components"][i]["parameter_set"];
      resolved["components"][i].erase("parameter_set");
    }
    try {
      system->add_component(name, std::move(component), multiple, c.where());
    } catch (const Error& e) {
      c.fail(e.what());
    }
  }

  // ---- overrides from the command line (--set), before initialization ----
  for (const auto& [full_name, text] : overrides.sets) {
    VariableHandle h;
    try {
      h = system->resolve(full_name);
    } catch (const Error& e) {
      throw_config(std::string("--set ") + full_name + ": " + e.what());
    }
    const auto& v = system->variable(h);
    if (h.causality != Causality::parameter && h.causality != Causality::input) {
      throw_config("--set " + full_name + ": the variable is " + to_string(h.causality) + "; only parameters and inputs can be set");
    }
    Component& comp = system->component(h.instance);
    json stored;
    if (v.type == VariableType::string) {
      comp.set_string(&h.reference, 1, &text);
      stored = text;
    } else {
      const double x = parse_value_text(text, v.type, "--set " + full_name);
      if (v.type == VariableType::real) {
        comp.set_real(&h.reference, 1, &x);
        stored = x;
      } else if (v.type == VariableType::integer) {
        const std::int64_t k = static_cast<std::int64_t>(x);
        comp.set_integer(&h.reference, 1, &k);
        stored = k;
      } else {
        const bool b = x != 0.0;
        comp.set_boolean(&h.reference, 1, &b);
        stored = b;
      }
    }
    const std::string& instance = system->name(h.instance);
    for (auto& rc : resolved["components"]) {
      if (rc["name"] == instance) rc["parameters"][v.name] = stored;
    }
  }

  // ---- connections ----
  if (root.has("connections")) {
    const Node connections = root.at("connections");
    connections.require_array();
    for (std::size_t i = 0; i < connections.value().size(); ++i) {
      const Node c = connections.at(i);
      c.allow_keys({"from", "to", "factor", "offset", "vector", "description"});
      const std::string from = c.at("from").string();
      const std::string to = c.at("to").string();
      const double factor = c.has("factor") ? c.at("factor").number() : 1.0;
      const double offset = c.has("offset") ? c.at("offset").number() : 0.0;
      if (c.has("vector") && c.at("vector").boolean()) {
        system->connect_vector(from, to, factor, offset, c.where());
      } else {
        system->connect(Connection{from, to, factor, offset, c.where()});
      }
    }
  }
  system->build();

  auto execution = std::make_unique<Execution>(std::move(system), s.base_step, s.start_time);

  // ---- events ----
  if (root.has("events")) {
    const Node events = root.at("events");
    events.require_array();
    for (std::size_t i = 0; i < events.value().size(); ++i) {
      const Node e = events.at(i);
      e.allow_keys({"time_s", "set", "ramp", "value", "duration_s", "description"});
      TimedEvent ev;
      ev.origin = e.where();
      ev.time = s.start_time + seconds_to_ns(e.at("time_s"), true);
      if (e.has("set") == e.has("ramp")) e.fail("an event has exactly one of \"set\" or \"ramp\" (the variable to change)");
      if (e.has("set")) {
        ev.kind = TimedEvent::Kind::set;
        ev.variable = e.at("set").string();
      } else {
        ev.kind = TimedEvent::Kind::ramp;
        ev.variable = e.at("ramp").string();
        ev.duration = seconds_to_ns(e.at("duration_s"), false);
      }
      const Node value = e.at("value");
      ev.value = value.value().is_boolean() ? (value.boolean() ? 1.0 : 0.0) : value.number();
      execution->add_event(ev);
    }
  }

  // ---- recording and operator inputs ----
  if (root.has("recording")) {
    const Node r = root.at("recording");
    r.allow_keys({"variables", "decimation"});
    if (r.has("variables")) s.record_patterns = string_list(r.at("variables"));
    if (r.has("decimation")) {
      const auto d = r.at("decimation").unsigned_integer();
      if (d < 1) r.at("decimation").fail("expected an integer >= 1");
      s.record_decimation = static_cast<int>(d);
    }
  }
  if (!overrides.record.empty()) {
    s.record_patterns = overrides.record;
    resolved["recording"]["variables"] = overrides.record;
  }
  try {
    expand_patterns(execution->system(), s.record_patterns);
  } catch (const Error& e) {
    throw_config(file + ": /recording/variables: " + e.what());
  }
  if (root.has("operator_inputs")) {
    const Node ops = root.at("operator_inputs");
    s.operator_inputs = string_list(ops);
    for (std::size_t i = 0; i < s.operator_inputs.size(); ++i) {
      std::vector<std::string> names;
      try {
        names = expand_patterns(execution->system(), {s.operator_inputs[i]});
      } catch (const Error& e) {
        ops.at(i).fail(e.what());
      }
      for (const auto& n : names) {
        const VariableHandle h = execution->system().resolve(n);
        const auto& v = execution->system().variable(h);
        const bool settable = h.causality == Causality::input ||
                              (h.causality == Causality::parameter && v.variability == Variability::tunable);
        if (!settable) ops.at(i).fail("operator input '" + n + "' is " + to_string(h.causality) + ", expected an input");
        for (const auto& c : execution->system().resolved_connections()) {
          if (c.to.instance == h.instance && c.to.type == h.type && c.to.reference == h.reference) {
            ops.at(i).fail("operator input '" + n + "' is driven by a connection; an operator cannot set it");
          }
        }
      }
    }
  }

  s.resolved = std::move(resolved);
  s.execution = std::move(execution);
  return s;
}

}  // namespace marops
