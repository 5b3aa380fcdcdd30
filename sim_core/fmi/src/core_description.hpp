#pragma once
// The core's model description of an FMU (its variables as the core's variable model, docs/fmi.md), from the checked
// modelDescription.xml alone: the in-process component and the parent side of an isolated one (which never loads the
// binary) describe an FMU alike. Core value references are positions per core type, in the order of the variables.
#include "description.hpp"
#include "marops/core/variable.hpp"

namespace marops::fmi {

ModelDescription core_description(const FmuDescription& fmu);

}  // namespace marops::fmi
