#pragma once
// Writing a system structure out: an .ssp (a zip with SystemStructure.ssd at its root and the other files under their
// paths) or an .ssd with the other files beside it under the same relative paths (resources/...).
#include <string>
#include <vector>

#include "marops/fmi_export/fmu_archive.hpp"

namespace marops::config::ssp {

// Throws Error(config) unless out ends in .ssp or .ssd (any case).
void check_package_name(const std::string& out);

// Writes out (.ssp or .ssd, any case); the entries' names are paths relative to the .ssd. Throws Error(config) for
// another extension, Error(io) when a file cannot be read or written.
void write_package(const std::string& out, const std::string& ssd_text, const std::vector<fmi_export::ArchiveEntry>& entries);

}  // namespace marops::config::ssp
