#include "plot_events.hpp"

#include <filesystem>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "marops/config/json_reader.hpp"
#include "run_record.hpp"

namespace marops::app {

namespace fs = std::filesystem;

namespace {

// A number as JSON writes it, a boolean as true/false.
std::string value_text(const config::JsonReader& v) {
  if (v.json().is_boolean()) return v.json().get<bool>() ? "true" : "false";
  std::ostringstream s;
  s << v.number("a number or a boolean");
  return s.str();
}

}  // namespace

std::vector<plot::TimeMarker> run_markers(const std::string& directory, double start_s) {
  std::vector<plot::TimeMarker> markers;
  const fs::path scenario = fs::path(directory) / "scenario.json";
  double base_step_s = 0;
  if (fs::exists(scenario)) {
    const nlohmann::json document = config::read_json_file(scenario.string());
    const config::JsonReader root(document, scenario.string());
    if (const auto step = root.find("base_step_s")) base_step_s = step->positive("a base step in seconds");
    if (const auto events = root.find("events")) {
      for (const auto& e : events->elements()) {
        plot::TimeMarker m;
        m.time_s = e.at("time_s").number("an event time in seconds");
        if (const auto d = e.find("description")) m.label = d->string();
        else m.label = e.at("set").string("a variable name") + " = " + value_text(e.at("value"));
        markers.push_back(std::move(m));
      }
    }
  }
  if (fs::exists(fs::path(directory) / "commands.jsonl")) {
    std::map<std::string, double> last;  // per variable, the value its last command set
    for (const auto& c : server::read_run_commands(directory)) {
      const auto before = last.find(c.variable);
      const bool same = before != last.end() && before->second == c.value;
      last[c.variable] = c.value;
      if (same) continue;  // a set-point stream repeats its value at every message: only the changes are marked
      std::ostringstream label;
      label << c.variable << " = " << c.value << (c.source.empty() ? "" : " (" + c.source + ")");
      markers.push_back({start_s + static_cast<double>(c.step) * base_step_s, label.str()});
    }
  }
  return markers;
}

}  // namespace marops::app
