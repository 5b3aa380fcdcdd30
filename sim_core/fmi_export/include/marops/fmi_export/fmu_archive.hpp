#pragma once
// Writes an FMU file (a zip archive, libzip) from its entries: the text or the file each entry holds.
#include <string>
#include <vector>

namespace marops::fmi_export {

struct ArchiveEntry {
  std::string name;         // path inside the archive, e.g. "binaries/linux64/MassSpringDamper.so"
  std::string text;         // the entry's bytes, when from_file is empty
  std::string from_file;    // else the file whose bytes it holds
};

// Replaces `path`. Throws Error(io) naming the file and libzip's message.
void write_fmu_archive(const std::string& path, const std::vector<ArchiveEntry>& entries);

}  // namespace marops::fmi_export
