#pragma once
// modelDescription.xml of a native component exported as an FMI 2.0 Co-Simulation FMU (docs/fmi.md, "Exporting"),
// written from the component's variable declarations. Knows nothing of files, scenarios or the command line: the
// caller gives the description (with the start values it wants written) and the experiment.
#include <optional>
#include <string>

#include "marops/core/variable.hpp"

namespace marops::fmi_export {

struct ExportedModel {
  std::string model_identifier;  // the binary's name (binaries/linux64/<id>.so); a C identifier
  std::string guid;              // export_guid(...)
  bool can_save_state = true;    // canGetAndSetFMUstate and canSerializeFMUstate
  // DefaultExperiment; an absent value is not written.
  std::optional<double> start_time_s, stop_time_s, step_size_s, tolerance;
};

// The XML text. The FMI variables are the description's, in its order, with its value references (unique per type,
// as FMI 2.0 requires); causality, variability and initial are chosen within the standard's allowed combinations:
//   parameter: fixed or tunable (a constant parameter is fixed), initial exact, start written;
//   input: discrete or continuous, start written;
//   output, local: initial calculated, no start (their value is computed by the model at initialization);
//   Integer, Boolean, String are never continuous (written discrete).
// An integer with named choices is an FMI 2.0 Enumeration (an integer on the C side: fmi2Get/SetInteger) whose
// declaredType is a TypeDefinitions SimpleType holding the choices as Items (name, value): one SimpleType per
// distinct list of choices, named "<first variable with it>.choices".
// Real variables carry unit, min, max; Integer and Enumeration min, max; every variable its description. Start values and bounds
// are written with 17 significant digits, so they read back bit-identical. Every output is in ModelStructure/Outputs
// (dependencies: the inputs it depends on without delay, "" for none) and in InitialUnknowns.
std::string model_description_xml(const ModelDescription& description, const ExportedModel& model);

// A C identifier made of the type name: every character outside [A-Za-z0-9_] becomes '_', a leading digit gets '_'.
std::string model_identifier_of(const std::string& type_name);

}  // namespace marops::fmi_export
