#pragma once
// An SSP 1.0 system structure as marops reads it (docs/fmi.md, "SSP"): what ssd_reader takes from the .ssd (and the
// .ssv and .ssm files it names), or osp_reader from an OSP-IS OspSystemStructure.xml, and ssp_scenario turns into a
// scenario document. Every item keeps where it was written
// ("<file>:<line>") for the messages of the scenario loader.
#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace marops::config::ssp {

// ssc:Unit: SI value = factor * value + offset; exponents of kg m s A K mol cd rad.
struct Unit {
  std::string name;
  std::array<int, 8> exponents{};
  double factor = 1.0;
  double offset = 0.0;
  std::string origin;
};
using Units = std::map<std::string, Unit>;

// ssc:Enumeration: items, each a name and an integer value, in document order.
struct Enumeration {
  std::string name;
  std::vector<std::pair<std::string, std::int64_t>> items;
  std::string origin;
};
using Enumerations = std::map<std::string, Enumeration>;

struct Connector {
  std::string name;
  std::string kind;         // input, output, parameter, calculatedParameter, inout
  std::string unit;         // "" when none is declared
  std::string enumeration;  // ssc:Enumeration name="...": an enumeration of the .ssd ("" when none)
  std::string origin;
};

// One value a parameter binding sets: a variable of a component, a JSON value as the scenario's "parameters" take it.
struct ParameterValue {
  std::string component;
  std::string variable;
  nlohmann::json value;
  // An ssv:Enumeration whose item no enumeration of the files names (neither the value's nor its connector's): the
  // item's name, resolved by the variable's own named choices when the scenario is loaded (native components).
  std::string enumeration_item;
  std::string origin;
};

struct Element {
  std::string name;
  std::string fmu;          // an FMU: its path relative to the .ssd's folder
  std::string native_type;  // a marops component: its registry type
  std::vector<Connector> connectors;
  std::optional<double> step_s;  // the instance's step (OSP-IS stepSize, marops's component annotation); none: the base step
  // Scenario keys of the component marops's component annotation carries ("integrator", "isolation", "timeout_s"),
  // as they are in a scenario's component entry; the scenario loader checks them.
  nlohmann::json settings = nlohmann::json::object();
  std::string origin;
};

struct Connection {
  std::string start_element, start_connector, end_element, end_connector;
  double factor = 1.0;
  double offset = 0.0;
  std::string origin;
};

struct SystemStructure {
  std::string name;
  std::string description;
  std::string origin;  // the root element
  std::vector<Element> elements;
  std::vector<Connection> connections;
  std::vector<ParameterValue> parameters;  // in the order applied (later ones override earlier ones)
  std::optional<double> start_time_s, stop_time_s, base_step_s;
  std::optional<double> tolerance;       // marops's experiment annotation
  std::optional<std::uint64_t> seed;     // marops's experiment annotation
  // marops's experiment annotation: <marops:Recording decimation="N"><marops:Variable name="pattern"/>...: the
  // scenario's "recording" section, as it is written there.
  std::optional<nlohmann::json> recording;
  std::string recording_origin;
  // marops's experiment annotation: <marops:Section name="events">JSON</marops:Section>: scenario sections as they
  // are written in a scenario (carried_sections), and where each was read.
  std::map<std::string, nlohmann::json> sections;
  std::map<std::string, std::string> section_origins;
  std::string experiment_origin;
};

}  // namespace marops::config::ssp
