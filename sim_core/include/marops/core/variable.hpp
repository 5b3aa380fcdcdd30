#pragma once
// Model description in the terms of FMI 2.0: every variable has a name, a value reference unique within its component
// and type, a type, a causality, a variability, a unit, a start value, optional min/max and a description.
// Arrays are named `name[1]`..`name[n]`.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "marops/core/enum_names.hpp"

namespace marops {

using value_ref = std::uint32_t;

enum class VariableType { real, integer, boolean, string };
enum class Causality { parameter, input, output, local };
enum class Variability { constant, fixed, tunable, discrete, continuous };

// The names of each enum's values (enum_names.hpp: name_of and value_named read them both ways), and to_string.
extern const EnumNames<VariableType, 4> variable_type_names;
extern const EnumNames<Causality, 4> causality_names;
extern const EnumNames<Variability, 5> variability_names;
const char* to_string(VariableType t);
const char* to_string(Causality c);
const char* to_string(Variability v);

struct VariableDescription {
  std::string name;
  value_ref reference = 0;  // unique per (component, type)
  VariableType type = VariableType::real;
  Causality causality = Causality::local;
  Variability variability = Variability::continuous;
  std::string unit;          // SI: m, s, rad, N, kg, ... ; "" for dimensionless
  double start_real = 0.0;   // start value for real/integer/boolean (integer and boolean stored exactly)
  std::string start_string;  // start value for string variables
  std::optional<double> min;
  std::optional<double> max;
  // A bound set by a real parameter of the same component (its value times factor), for inputs whose allowed range
  // is a limit of the model, e.g. a speed set-point within [-speed_max, speed_max]. Read where the bound is needed
  // (the protocol's catalogue, once the parameters are set); min/max, when also given, still apply.
  struct ParameterBound {
    std::string parameter;
    double factor = 1.0;
  };
  std::optional<ParameterBound> min_from, max_from;
  // For integer variables that choose among alternatives: every allowed value with its name.
  struct Choice {
    std::int64_t value = 0;
    std::string name;
  };
  std::vector<Choice> choices;
  std::string description;
  // For string parameters naming a file: a relative value in a parameter set file is relative to that file (the
  // scenario loader rewrites it relative to the scenario file, which the model resolves against).
  bool file_path = false;
  // For outputs: the inputs (by name) this output depends on without delay (FMI ModelStructure). Used only for the
  // algebraic-loop check; an empty list means the output is computed from state alone.
  std::vector<std::string> direct_dependencies;
};

struct ModelDescription {
  std::string type_name;  // e.g. "MassSpringDamper"
  std::string description;
  std::vector<VariableDescription> variables;

  // nullptr when not found
  const VariableDescription* find(const std::string& name) const;
};

}  // namespace marops
