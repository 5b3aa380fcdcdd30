#include "marops/fmi_export/fmu_archive.hpp"

#include <zip.h>

#include <cstdio>

#include "marops/core/error.hpp"

namespace marops::fmi_export {

void write_fmu_archive(const std::string& path, const std::vector<ArchiveEntry>& entries) {
  std::remove(path.c_str());
  int code = 0;
  zip_t* archive = zip_open(path.c_str(), ZIP_CREATE | ZIP_TRUNCATE, &code);
  if (!archive) {
    zip_error_t error;
    zip_error_init_with_code(&error, code);
    const std::string message = zip_error_strerror(&error);
    zip_error_fini(&error);
    throw Error(ErrorCategory::io, path + ": cannot create the FMU (" + message + ")");
  }
  const auto fail = [&](const std::string& what) {
    const std::string message = what + " (" + zip_strerror(archive) + ")";
    zip_discard(archive);
    throw Error(ErrorCategory::io, path + ": " + message);
  };
  for (const ArchiveEntry& e : entries) {
    zip_source_t* source = e.from_file.empty() ? zip_source_buffer(archive, e.text.data(), e.text.size(), 0)
                                               : zip_source_file(archive, e.from_file.c_str(), 0, -1);
    if (!source) fail("cannot read " + (e.from_file.empty() ? e.name : e.from_file));
    if (zip_file_add(archive, e.name.c_str(), source, ZIP_FL_OVERWRITE | ZIP_FL_ENC_UTF_8) < 0) {
      zip_source_free(source);
      fail("cannot add " + e.name);
    }
  }
  if (zip_close(archive) < 0) fail("cannot write the archive");
}

}  // namespace marops::fmi_export
