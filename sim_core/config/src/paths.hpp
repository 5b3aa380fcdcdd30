#pragma once
// Paths written in one file and read relative to another: a parameter set's data files, an extended scenario's
// parameter sets and data files, all rewritten to be relative to the scenario that is loaded.
#include <filesystem>
#include <string>

namespace marops::config {

// The path that names `target` when joined to `folder` (folder / result is target as a file): relative to folder when
// both are relative or both absolute and a lexical relation exists; otherwise the target's absolute path (an absolute
// target against a relative folder, or a folder that climbs out further than the target). Never empty.
std::string path_relative_to(const std::filesystem::path& target, const std::filesystem::path& folder);

}  // namespace marops::config
