#pragma once
// What an exported FMU instantiates: the component type, the guid, the scenario seed and the parameter values,
// written by `marops export-fmu` into resources/marops_component.json and read by the FMU's fmi2Instantiate.
//   {"type": "MassSpringDamper", "guid": "{...}", "seed": 42,
//    "parameters": [{"name": "k", "real": 2.0}, {"name": "n", "integer": 3}, {"name": "on", "boolean": true},
//                   {"name": "table", "string": "table.csv"}]}
// Numbers pass exactly (a double as its shortest round-trip text, an integer as its 64-bit decimal). A string
// parameter that names a file is relative to resources/, where the command copies the file.
#include <cstdint>
#include <string>
#include <vector>

#include "marops/core/instance_seed.hpp"
#include "marops/core/variable.hpp"

namespace marops::fmi_export {

struct ParameterValue {
  std::string name;
  VariableType type = VariableType::real;
  double real = 0.0;
  std::int64_t integer = 0;  // integer, and boolean as 0/1
  std::string text;
};

struct ComponentSpec {
  std::string type;
  std::string guid;
  std::uint64_t seed = 0;  // the scenario's seed; the instance's is mixed with its instance name (instance_seed)
  std::vector<ParameterValue> parameters;
};

std::string spec_json(const ComponentSpec& spec);
// Throws Error(config) naming `file` for malformed text or a missing key.
ComponentSpec parse_spec(const std::string& text, const std::string& file);

// The seed of an instance: marops::instance_seed (marops/core/instance_seed.hpp), as the scenario loader mixes it.
using marops::instance_seed;

}  // namespace marops::fmi_export
