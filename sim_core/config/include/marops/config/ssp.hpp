#pragma once
// SSP 1.0 import (docs/fmi.md, "SSP"): a SystemStructureDescription (.ssd) or a System Structure Package (.ssp, a zip
// with SystemStructure.ssd and resources/) translated into the scenario document load_scenario_json takes, so that an
// SSP runs wherever a scenario does (load_scenario picks the reader by the file's extension). Errors name the .ssd,
// .ssv or .ssm file and line:
//   system.ssd:14: startConnector 'y2': component 'push' declares no connector of that name (did you mean: y?)
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "marops/config/scenario.hpp"

namespace marops {

// Whether path names a system structure: an SSP file by its extension (.ssd or .ssp, any case), or an OSP-IS file,
// whose name ends with OspSystemStructure.xml (docs/fmi.md, "OSP-IS system structures").
bool is_system_structure_file(const std::string& path);

struct SspDocument {
  nlohmann::json scenario;  // the scenario document
  std::string file;         // the file name to load it under: FMU paths are relative to its folder
  std::string name;         // how messages call the .ssd ("x.ssd", or "x.ssp/SystemStructure.ssd")
  // Where each entry was written, "<file>:<line>", by JSON pointer ("/components/1", "/connections/0", ...).
  std::map<std::string, std::string> origins;
  struct ConnectorEntry {
    std::string component, connector, origin;
  };
  std::vector<ConnectorEntry> connectors;  // every declared connector: each must be a variable of its component
  // ssv:Enumeration values whose item no enumeration of the files gives a value: the scenario holds the item's name
  // at /components/<component>/parameters/<variable>; load_ssp_scenario resolves it by the variable's named choices.
  struct EnumerationItem {
    std::size_t component = 0;
    std::string variable, item, origin;
  };
  std::vector<EnumerationItem> enumeration_items;
};

// Reads an .ssd or an OspSystemStructure.xml, or extracts an .ssp into cache_directory (empty: the FMU cache, keyed
// by the file's content) and reads its SystemStructure.ssd. Throws Error(config) naming file and line, Error(io) when a file cannot be read.
SspDocument read_ssp_document(const std::string& path, const std::string& cache_directory = {});

// read_ssp_document, then load_scenario_json; the loader's messages are led by the .ssd line of the entry they name.
// An ssv:Enumeration value left to its variable is resolved by the named choices of the native component type's
// variable; an unknown item is refused at its line, listing the choices (an FMU's needs an enumeration in the files).
Scenario load_ssp_scenario(const std::string& path, const ComponentRegistry& registry,
                           const ScenarioOverrides& overrides = {});

}  // namespace marops
