#pragma once
// The project's own file format for a HydroDatabase (text, documented in docs/models/hydro_database.md): keyword
// blocks of numbers written with 17 significant digits, so that write-then-read is exact.
#include <string>

#include "marops/models/seakeeping/hydro_database.hpp"

namespace marops::models::seakeeping {

std::string format_hydro_database(const HydroDatabase& db);
// Throws Error(config) naming `source`, the line and what was expected.
HydroDatabase parse_hydro_database(const std::string& text, const std::string& source);

// Files: Error(io) when unreadable or unwritable.
void write_hydro_database(const HydroDatabase& db, const std::string& path);
HydroDatabase read_hydro_database(const std::string& path);

// The whole file as bytes (for content hashes of inputs); Error(io) naming `what` when unreadable.
std::string read_file_bytes(const std::string& path, const std::string& what);

}  // namespace marops::models::seakeeping
