#pragma once
// Reading an SSP 1.0 SystemStructureDescription (.ssd) into a SystemStructure (ssp_model.hpp): components, their
// connectors, connections with their linear transformations and unit conversions, parameter bindings and the default
// experiment. Everything marops does not support is refused naming the file and line (docs/fmi.md, "SSP").
#include <string>

#include "ssp_model.hpp"

namespace marops::config::ssp {

// The MIME type of an FMU component (the default) and marops's own type of a native component, whose source is
// "marops:<registry type>".
inline constexpr const char* fmu_component_type = "application/x-fmu-sharedlibrary";
inline constexpr const char* marops_component_type = "application/x-marops-component";
inline constexpr const char* marops_source_scheme = "marops:";
// The annotation type of the base step: <ssc:Annotation type="org.marops.experiment"> whose child element (or the
// annotation itself) has baseStep="<seconds>", and optionally seed="<integer>" and tolerance="<relative tolerance>".
inline constexpr const char* experiment_annotation = "org.marops.experiment";
// The annotation of a component's own step: <ssc:Annotation type="org.marops.component"> whose child element (or the
// annotation itself) has stepSize="<seconds>" (an integer multiple of the base step).
inline constexpr const char* component_annotation = "org.marops.component";
// The scenario sections the experiment annotation carries as JSON text, one <marops:Section name="..."> each (SSP
// has no place for them; they name variables, not files). A scene names files and is not carried.
inline constexpr const char* carried_sections[] = {"events", "operator_inputs", "environment", "alarms"};
constexpr double default_base_step_s = 0.01;

// Reads path; messages call it `name` (the path, or "<x.ssp>/SystemStructure.ssd"). Throws Error(config)
// "<name>:<line>: ...", Error(io) when a file cannot be read.
SystemStructure read_ssd(const std::string& path, const std::string& name);

}  // namespace marops::config::ssp
