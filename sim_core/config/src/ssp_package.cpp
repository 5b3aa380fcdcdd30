#include "ssp_package.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>

#include "marops/core/error.hpp"

namespace marops::config::ssp {

namespace fs = std::filesystem;

namespace {

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  out.close();
  if (!out) throw Error(ErrorCategory::io, path.string() + ": cannot write the file");
}

std::string extension_of(const std::string& out) {
  std::string extension = fs::path(out).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}

}  // namespace

void check_package_name(const std::string& out) {
  const std::string extension = extension_of(out);
  if (extension != ".ssp" && extension != ".ssd") {
    throw_config(out + ": expected a file name ending in .ssp (a System Structure Package) or .ssd (the system "
                       "structure, with its files in resources/ beside it)");
  }
}

void write_package(const std::string& out, const std::string& ssd_text, const std::vector<fmi_export::ArchiveEntry>& entries) {
  check_package_name(out);
  const std::string extension = extension_of(out);
  const fs::path folder = fs::absolute(out).parent_path();
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec) throw Error(ErrorCategory::io, folder.string() + ": cannot create the folder (" + ec.message() + ")");
  if (extension == ".ssp") {
    std::vector<fmi_export::ArchiveEntry> all{{"SystemStructure.ssd", ssd_text, {}}};
    all.insert(all.end(), entries.begin(), entries.end());
    fmi_export::write_fmu_archive(out, all);
    return;
  }
  for (const auto& e : entries) {
    const fs::path target = folder / e.name;
    fs::create_directories(target.parent_path(), ec);
    if (ec) throw Error(ErrorCategory::io, target.parent_path().string() + ": cannot create the folder (" + ec.message() + ")");
    if (e.from_file.empty()) {
      write_text(target, e.text);
    } else {
      fs::copy_file(e.from_file, target, fs::copy_options::overwrite_existing, ec);
      if (ec) throw Error(ErrorCategory::io, target.string() + ": cannot copy " + e.from_file + " there (" + ec.message() + ")");
    }
  }
  write_text(out, ssd_text);
}

}  // namespace marops::config::ssp
