#pragma once
// The FMU cache's extraction for other zip packages of files (an SSP's .ssp): the archive unzipped once into
// <cache>/<cache_key(path)> (fmu.hpp), through a temporary folder renamed into place; entries whose names would leave
// the folder are refused. Throws Error(config) for a file that is not a zip archive, Error(io) for files and folders
// that cannot be read or written.
#include <string>

namespace marops::fmi {

std::string extract_fmu(const std::string& fmu_path, const std::string& cache_directory);

}  // namespace marops::fmi
