#pragma once
// The System Structure Package (.ssp): a zip archive with SystemStructure.ssd at its root and the files it names
// (FMUs, .ssv, .ssm) under resources/, extracted like an FMU into the cache keyed by the file's content.
#include <string>

namespace marops::config::ssp {

// The path of the extracted SystemStructure.ssd. Throws Error(config) for a file that is not a zip archive or has no
// SystemStructure.ssd at its root, Error(io) when it cannot be read or the cache cannot be written.
std::string extract_ssp(const std::string& ssp_path, const std::string& cache_directory);

}  // namespace marops::config::ssp
