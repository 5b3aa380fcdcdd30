#pragma once
// An FMU's modelDescription.xml as marops reads it (FMI 1.0, 2.0 and 3.0 Co-Simulation), and its checks. FMI 1.0
// variables are checked by FMI 1.0's rules and then held in FMI 2.0's terms (causality, variability). Parsed with
// pugixml; every error names the file and the line ("<fmu>: modelDescription.xml:<line>: ...").
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "marops/core/variable.hpp"

namespace marops::fmi {

// The FMI variable types. FMI 2 uses float64 (Real), int32 (Integer), boolean, string and enumeration.
enum class FmiType {
  float64, float32, int8, uint8, int16, uint16, int32, uint32, int64, uint64, boolean, string, binary, enumeration
};
const char* to_string(FmiType t);
// The core type a value of t passes as: floats as real, integers and enumerations as integer, binary as string (hex).
VariableType core_type(FmiType t);

struct FmiVariable {
  std::string name;
  std::uint32_t reference = 0;
  FmiType type = FmiType::float64;
  std::string causality = "local";  // as written: parameter calculatedParameter structuralParameter input output
                                    // local independent
  std::string variability;          // as written, or the standard's default
  std::string initial;              // as written ("" when absent)
  std::string unit;
  std::string description;
  std::vector<std::string> start;   // one text per element; empty when there is no start value
  std::optional<double> min, max;
  std::size_t count = 1;            // FMI 3 arrays: the number of elements (a fixed Dimension)
  std::vector<VariableDescription::Choice> choices;  // enumerations
  std::vector<std::size_t> dependencies;             // outputs: the variables they depend on (positions)
  bool dependencies_given = false;
  bool sets_dimension = false;  // FMI 3: a structural parameter that sizes an array (kept at its start value)
  bool negated = false;         // FMI 1.0 alias="negatedAlias" (Real, Integer): minus its base variable's value
  int line = 0;
};

struct FmuDescription {
  std::string file;        // the FMU, for messages
  int version = 2;         // 1, 2 or 3
  std::string model_name;
  std::string description;
  std::string model_identifier;
  std::string token;       // FMI 1 and 2 guid, FMI 3 instantiationToken
  std::string mime_type;   // FMI 1: the Co-Simulation mime type fmiInstantiateSlave gets
  bool can_get_set_state = false;
  bool can_serialize_state = false;
  std::vector<FmiVariable> variables;
};

// Parses and checks modelDescription.xml (its text). Throws Error(config) naming file, line and what was expected:
// malformed XML, another fmiVersion, no CoSimulation element (FMI 1.0: no Implementation with CoSimulation_StandAlone
// or CoSimulation_Tool), duplicate names, value references clashing, causality /
// variability / initial combinations the standard forbids, start values out of their own min/max, FMI 3 clocks.
FmuDescription parse_description(const std::string& xml, const std::string& fmu_file);

// The standard's rules on one variable (description_rules.cpp). Returns "" when the variable is valid. For FMI 1.0
// only the rules on values (start within min/max, numbers, booleans): its causality and variability were checked in
// FMI 1.0's terms as the description was read (fmi1_combination_problem).
std::string check_variable(const FmiVariable& v, int version);
// FMI 1.0's rules on causality, variability, type and start, in its own terms. Returns "" when they hold.
std::string fmi1_combination_problem(const std::string& causality, const std::string& variability, FmiType type,
                                     bool has_start);

}  // namespace marops::fmi
