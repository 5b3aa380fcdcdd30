#pragma once
// The three standards' imports (fmi1_component.cpp, fmi2_component.cpp, fmi3_component.cpp), each from a checked
// description and the FMU's extracted folder: they find the platform's binary, load it and bind the standard's
// functions.
#include <memory>
#include <string>

#include "fmu_component.hpp"

namespace marops::fmi {

std::unique_ptr<Component> make_fmi1_component(FmuDescription fmu, const std::string& folder, LogSink log);
std::unique_ptr<Component> make_fmi2_component(FmuDescription fmu, const std::string& folder, LogSink log);
std::unique_ptr<Component> make_fmi3_component(FmuDescription fmu, const std::string& folder, LogSink log);

}  // namespace marops::fmi
