#include "marops/config/scenario.hpp"

#include <filesystem>
#include <iomanip>
#include <limits>
#include <sstream>

#include "extends.hpp"
#include "marops/config/json_reader.hpp"
#include "marops/config/scene.hpp"
#include "marops/config/ssp.hpp"
#include "marops/core/error.hpp"
#include "marops/core/instance_seed.hpp"
#include "marops/fmi/fmu.hpp"
#include "paths.hpp"
#include "scenario_load.hpp"
#include "sections.hpp"
#include "values.hpp"

namespace marops {

namespace fs = std::filesystem;
using nlohmann::json;
using config::JsonReader;

namespace {

// The component type of an imported FMU (its file in the component's "fmu" key); every other type is the registry's.
constexpr const char* fmu_type = "fmu";

// A number in messages: up to 12 significant digits, no trailing zeros (9.2e9 s is "9200000000").
std::string number_text(double x) {
  std::ostringstream out;
  out << std::setprecision(12) << x;
  return out.str();
}

time_ns seconds_to_ns(const JsonReader& n, bool allow_zero) {
  const std::string what = std::string(allow_zero ? "a number of seconds >= 0" : "a positive number of seconds") +
                           " up to " + number_text(max_seconds);
  const double s = allow_zero ? n.non_negative(what) : n.positive(what);
  if (s > max_seconds) n.expected(what, config::JsonProblem::out_of_range);
  return from_seconds(s);
}

// Records where each value of a "parameters" object came from (array elements as name[1], name[2], ... as applied).
void record_origins(const JsonReader& parameters, const std::string& instance, Scenario& s) {
  for (const auto& [key, n] : parameters.members()) {
    if (n.json().is_array()) {
      for (std::size_t i = 0; i < n.size(); ++i) {
        s.value_origins[instance + "." + key + "[" + std::to_string(i + 1) + "]"] = n.at(i).where();
      }
    }
    s.value_origins[instance + "." + key] = n.where();
  }
}

void read_integrator(const JsonReader& in, double tolerance, SetupContext& context) {
  in.allow_keys({"method", "relative_tolerance", "absolute_tolerance", "max_step_s", "max_steps"});
  context.integrator_overridden = true;
  context.integrator.relative_tolerance = tolerance;
  context.integrator.absolute_tolerance = tolerance * 1e-2;
  if (const auto m = in.find("method")) {
    const std::string method = m->string("\"adams\" or \"bdf\"");
    if (method == "adams") context.integrator.method = IntegratorOptions::Method::adams;
    else if (method == "bdf") context.integrator.method = IntegratorOptions::Method::bdf;
    else m->expected("\"adams\" or \"bdf\"", config::JsonProblem::out_of_range);
  }
  if (const auto r = in.find("relative_tolerance")) context.integrator.relative_tolerance = r->positive();
  if (const auto a = in.find("absolute_tolerance")) context.integrator.absolute_tolerance = a->positive();
  if (const auto s = in.find("max_step_s")) context.integrator.max_step_s = s->positive();
  if (const auto n = in.find("max_steps")) {
    const auto steps = n->unsigned_integer("an integer from 1 to 10^9");
    if (steps < 1 || steps > 1'000'000'000) n->expected("an integer from 1 to 10^9", config::JsonProblem::out_of_range);
    context.integrator.max_steps_per_macro = static_cast<long>(steps);
  }
}

// One component: created, set up, its parameter set and parameters applied, added to the system. Returns the merged
// parameters for the resolved scenario.
json add_component(const JsonReader& c, Scenario& s, const fs::path& directory, const ComponentRegistry& registry,
                   bool isolate_fmus, System& system) {
  // parameter_set_resolved_from: informational, in resolved scenarios (written next to the results of a run).
  c.allow_keys({"name", "type", "fmu", "isolation", "timeout_s", "parameter_set", "parameters", "step_s", "integrator",
                "description", "parameter_set_resolved_from"});
  const std::string name = c.at("name").string("an instance name");
  if (system.has_instance(name)) c.at("name").fail("instance '" + name + "' is defined twice");
  s.instance_origins[name] = c.where();
  const std::string type = c.at("type").string("a component type");
  std::unique_ptr<Component> component;
  if (type == fmu_type) {
    // An imported FMU: "fmu" names its file, relative to the scenario's folder (docs/fmi.md).
    const JsonReader file = c.at("fmu");
    const fs::path fmu_path = directory / file.string("an FMU file (relative to the scenario)");
    fmi::ImportOptions options;
    options.isolation = isolate_fmus ? fmi::Isolation::process : fmi::Isolation::in_process;
    if (const auto i = c.find("isolation")) {
      const std::string what = "\"in_process\" or \"process\"";
      const std::string isolation = i->string(what);
      if (isolation == "process") options.isolation = fmi::Isolation::process;
      else if (isolation == "in_process") options.isolation = fmi::Isolation::in_process;
      else i->expected(what, config::JsonProblem::out_of_range);
    }
    if (const auto t = c.find("timeout_s")) {
      const std::string what = "a wall-clock time in seconds > 0 and <= " + number_text(fmi::max_timeout_s);
      options.timeout_s = t->positive(what);
      if (options.timeout_s > fmi::max_timeout_s) t->expected(what, config::JsonProblem::out_of_range);
      if (options.isolation != fmi::Isolation::process) {
        t->fail("\"timeout_s\" limits an FMU run with \"isolation\": \"process\"; this one runs in process");
      }
    }
    try {
      component = fmi::import_fmu(fmu_path.string(), options);
    } catch (const Error& e) {
      file.fail(e.what());
    }
  } else {
    if (c.has("fmu")) c.at("fmu").fail("\"fmu\" names the file of a component of type \"fmu\"; this one is '" + type + "'");
    for (const char* key : {"isolation", "timeout_s"}) {
      if (c.has(key)) c.at(key).fail(std::string("\"") + key + "\" is for a component of type \"fmu\"; this one is '" + type + "'");
    }
    try {
      component = registry.create(type);
    } catch (const Error& e) {
      c.at("type").fail(e.what());
    }
  }

  int multiple = 1;
  if (const auto st = c.find("step_s")) {
    const time_ns step = seconds_to_ns(*st, false);
    if (step % s.base_step != 0) {
      st->fail("step " + std::to_string(to_seconds(step)) + " s is not an integer multiple of the base step " +
               std::to_string(to_seconds(s.base_step)) + " s");
    }
    if (step <= 0 || step / s.base_step > std::numeric_limits<int>::max()) {
      st->fail("step " + std::to_string(to_seconds(step)) + " s: expected a positive multiple of the base step " +
               std::to_string(to_seconds(s.base_step)) + " s of at most 2^31 - 1 base steps");
    }
    multiple = static_cast<int>(step / s.base_step);
  }

  SetupContext context;
  context.instance_name = name;
  context.start_time = s.start_time;
  context.stop_time = s.duration > 0 ? s.start_time + s.duration : 0;
  context.tolerance = s.tolerance;
  context.seed = instance_seed(s.seed, name);
  context.data_directory = directory.string();
  if (const auto in = c.find("integrator")) read_integrator(*in, s.tolerance, context);
  component->setup(context);

  // Parameter set files first (one name, or a list applied in order: a later file overrides an earlier one), then the
  // scenario's own values override them.
  json merged = json::object();
  if (const auto ref = c.find("parameter_set")) {
    std::vector<JsonReader> files;
    if (ref->json().is_array()) {
      for (const auto& f : ref->elements()) files.push_back(f);
    } else {
      files.push_back(*ref);
    }
    for (const JsonReader& file : files) {
      const fs::path set_path = directory / file.string("a parameter set file (relative to the scenario)");
      const json set = config::read_json_file(set_path.string(), file.where());
      const JsonReader set_root(set, set_path.string());
      set_root.allow_keys({"description", "source", "parameters", "notes"});
      // File parameters in the set are relative to the set's file: rewrite them relative to the scenario's directory
      // (the model resolves them against it).
      json set_values = set_root.at("parameters").json();
      for (auto& [key, value] : set_values.items()) {
        const VariableDescription* v = component->description().find(key);
        if (!v || !v->file_path || !value.is_string() || value.get<std::string>().empty()) continue;
        const fs::path data_file(value.get<std::string>());
        if (data_file.is_absolute()) continue;
        value = config::path_relative_to(set_path.parent_path() / data_file, directory);
      }
      const JsonReader set_params(set_values, set_path.string(), "/parameters");
      config::apply_parameters(*component, name, set_params);
      record_origins(set_params, name, s);
      for (const auto& [k, v] : set_values.items()) merged[k] = v;
    }
  }
  if (const auto params = c.find("parameters")) {
    config::apply_parameters(*component, name, *params);
    record_origins(*params, name, s);
    for (const auto& [k, v] : params->json().items()) merged[k] = v;
  }
  try {
    system.add_component(name, std::move(component), multiple, c.where());
  } catch (const Error& e) {
    c.fail(e.what());
  }
  return merged;
}

void add_connections(const JsonReader& connections, System& system) {
  for (const auto& c : connections.elements()) {
    c.allow_keys({"from", "to", "factor", "offset", "vector", "description"});
    const std::string from = c.at("from").string("a variable name (instance.variable)");
    const std::string to = c.at("to").string("a variable name (instance.variable)");
    const double factor = c.has("factor") ? c.at("factor").number() : 1.0;
    const double offset = c.has("offset") ? c.at("offset").number() : 0.0;
    if (c.has("vector") && c.at("vector").boolean()) {
      system.connect_vector(from, to, factor, offset, c.where());
    } else {
      system.connect(Connection{from, to, factor, offset, c.where()});
    }
  }
}

void add_events(const JsonReader& events, Scenario& s, Execution& execution) {
  const time_ns start_time = s.start_time;
  for (const auto& e : events.elements()) {
    e.allow_keys({"time_s", "set", "ramp", "value", "duration_s", "description"});
    TimedEvent ev;
    ev.origin = e.where();
    ev.time = start_time + seconds_to_ns(e.at("time_s"), true);
    s.event_times.push_back({ev.time, e.at("time_s").where()});
    if (e.has("set") == e.has("ramp")) e.fail("an event has exactly one of \"set\" or \"ramp\" (the variable to change)");
    if (e.has("set")) {
      ev.kind = TimedEvent::Kind::set;
      ev.variable = e.at("set").string("a variable name (instance.variable)");
    } else {
      ev.kind = TimedEvent::Kind::ramp;
      ev.variable = e.at("ramp").string("a variable name (instance.variable)");
      ev.duration = seconds_to_ns(e.at("duration_s"), false);
    }
    const JsonReader value = e.at("value");
    ev.value = value.json().is_boolean() ? (value.boolean() ? 1.0 : 0.0) : value.number("a number or a boolean");
    execution.add_event(ev);
  }
}

}  // namespace

Scenario load_scenario(const std::string& path, const ComponentRegistry& registry, const ScenarioOverrides& overrides) {
  // An SSP system structure (.ssd, .ssp) or an OSP-IS OspSystemStructure.xml is translated into a scenario document
  // (ssp_scenario.cpp).
  if (is_system_structure_file(path)) return load_ssp_scenario(path, registry, overrides);
  return load_scenario_json(config::read_json_file(path), path, registry, overrides);
}

Scenario load_scenario_text(std::string_view text, const std::string& file, const ComponentRegistry& registry,
                            const ScenarioOverrides& overrides) {
  return load_scenario_json(config::parse_json(text, file), file, registry, overrides);
}

Scenario load_scenario_json(const json& document, const std::string& file, const ComponentRegistry& registry,
                            const ScenarioOverrides& overrides) {
  return config::load_scenario_checked(document, file, registry, overrides, {});
}

Scenario config::load_scenario_checked(const json& document, const std::string& file, const ComponentRegistry& registry,
                                       const ScenarioOverrides& overrides, const ComponentsCheck& after_components) {
  std::vector<std::string> chain{fs::path(file).lexically_normal().string()};
  const json expanded = config::resolve_extends(document, file, chain, config::file_parameter_test(registry));
  const JsonReader root(expanded, file);
  root.allow_keys({"name", "description", "base_step_s", "start_time_s", "duration_s", "seed", "tolerance",
                   "components", "connections", "events", "recording", "operator_inputs", "environment", "alarms",
                   "scene", "notes"});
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
  if (to_seconds(s.start_time) + to_seconds(s.duration) > max_seconds) {
    throw_config(file + ": start_time_s + duration_s must not exceed " + number_text(max_seconds) +
                 " s, got " + number_text(to_seconds(s.start_time) + to_seconds(s.duration)));
  }
  s.seed = overrides.seed ? *overrides.seed : (root.has("seed") ? root.at("seed").unsigned_integer() : 0);
  s.tolerance = root.has("tolerance") ? root.at("tolerance").positive() : 1e-6;

  json resolved = expanded;
  resolved["base_step_s"] = to_seconds(s.base_step);
  resolved["duration_s"] = to_seconds(s.duration);
  resolved["seed"] = s.seed;

  auto system = std::make_unique<System>();
  const JsonReader components = root.at("components");
  if (components.elements().empty()) components.fail("expected at least one component");
  for (std::size_t i = 0; i < components.size(); ++i) {
    json& rc = resolved["components"][i];
    rc["parameters"] = add_component(components.at(i), s, directory, registry, overrides.isolate_fmus, *system);
    if (rc.contains("parameter_set")) {
      rc["parameter_set_resolved_from"] = rc["parameter_set"];
      rc.erase("parameter_set");
    }
  }

  if (after_components) after_components(*system);

  // Values given from outside the file, before initialization.
  for (const auto& value : overrides.sets) {
    const json stored = config::apply_override(*system, value);
    const VariableHandle h = system->resolve(value.variable);
    const std::string& instance = system->name(h.instance);
    s.value_origins[instance + "." + system->variable(h).name] = value.origin.empty() ? value.variable : value.origin;
    for (auto& rc : resolved["components"]) {
      if (rc["name"] == instance) rc["parameters"][system->variable(h).name] = stored;
    }
  }

  if (const auto connections = root.find("connections")) add_connections(*connections, *system);
  system->build();

  auto execution = std::make_unique<Execution>(std::move(system), s.base_step, s.start_time);
  if (const auto events = root.find("events")) add_events(*events, s, *execution);

  if (const auto r = root.find("recording")) {
    r->allow_keys({"variables", "decimation"});
    if (r->has("variables")) s.record_patterns = r->at("variables").strings("a variable name or pattern");
    if (const auto d = r->find("decimation")) {
      const auto decimation = d->unsigned_integer("an integer from 1 to 10^9");
      if (decimation < 1 || decimation > 1'000'000'000) d->expected("an integer from 1 to 10^9", config::JsonProblem::out_of_range);
      s.record_decimation = static_cast<int>(decimation);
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
  const System& assembled = execution->system();
  if (const auto ops = root.find("operator_inputs")) s.operator_inputs = config::parse_operator_inputs(*ops, assembled);
  if (const auto env = root.find("environment")) s.environment = config::parse_environment(*env, assembled);
  if (const auto alarms = root.find("alarms")) s.alarms = config::parse_alarms(*alarms, assembled);
  if (const auto scene = root.find("scene")) {
    scene->allow_keys({"hull", "crane", "description"});
    if (const auto hull = scene->find("hull")) s.hull = config::parse_scene_hull(*hull, *execution, directory.string());
    if (const auto crane = scene->find("crane")) s.crane = config::parse_scene_crane(*crane, assembled);
  }

  s.resolved = std::move(resolved);
  s.execution = std::move(execution);
  return s;
}

void initialize_scenario(Scenario& scenario) {
  try {
    scenario.execution->initialize();
  } catch (const ParameterError& e) {
    const std::string key = e.instance() + "." + e.parameter();
    if (const auto set = scenario.value_origins.find(key); set != scenario.value_origins.end()) {
      throw_config(set->second + ": " + e.what());
    }
    const auto entry = scenario.instance_origins.find(e.instance());
    if (entry == scenario.instance_origins.end()) throw;
    const System& system = scenario.execution->system();
    const bool declared = system.has_instance(e.instance()) &&
                          system.component(system.instance_index(e.instance())).description().find(e.parameter()) != nullptr;
    throw_config(entry->second + ": " + e.what() +
                 (declared ? " (the model's default: the scenario does not set it)" : ""));
  }
}

void check_events_before_end(const Scenario& scenario) {
  const time_ns end = scenario.start_time + scenario.duration;
  for (const auto& e : scenario.event_times) {
    if (e.time < end) continue;
    throw_config(e.origin + ": expected an event time before the end of the run (" +
                 number_text(to_seconds(scenario.duration)) + " s), got " +
                 number_text(to_seconds(e.time - scenario.start_time)));
  }
}

}  // namespace marops
