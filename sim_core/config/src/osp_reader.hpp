#pragma once
// Reading an OSP-IS system structure (OspSystemStructure.xml, namespace
// http://opensimulationplatform.com/MSMI/OSPSystemStructure) into a SystemStructure: simulators with their step
// sizes and initial values, variable connections, start time and base step (docs/fmi.md, "OSP-IS system structures").
#include <string>

#include "ssp_model.hpp"

namespace marops::config::ssp {

inline constexpr const char* ns_osp = "http://opensimulationplatform.com/MSMI/OSPSystemStructure";

// Whether path names an OSP-IS file: its name ends with OspSystemStructure.xml (any case).
bool is_osp_file(const std::string& path);

// Throws Error(config) "<path>:<line>: ...", Error(io) when the file cannot be read.
SystemStructure read_osp(const std::string& path);

}  // namespace marops::config::ssp
