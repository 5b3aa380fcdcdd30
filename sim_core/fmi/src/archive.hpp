#pragma once
// The FMU as a zip archive (libzip): its modelDescription.xml and its extraction into the cache.
#include <string>

namespace marops::fmi {

// The text of modelDescription.xml. Throws Error(config) for a file that is not a zip archive or has no
// modelDescription.xml at its root, Error(io) when it cannot be read.
std::string read_model_description(const std::string& fmu_path);

// The folder holding the FMU's extracted files: <cache>/<cache_key>, extracted now when absent (into a temporary
// folder renamed into place; a concurrent extraction that wins the rename is used instead). Refuses entries whose
// names leave the folder (absolute or with ".." parts).
std::string extract_fmu(const std::string& fmu_path, const std::string& cache_directory);

}  // namespace marops::fmi
