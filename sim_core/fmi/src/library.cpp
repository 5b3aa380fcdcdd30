#include "library.hpp"

#include <dlfcn.h>

#include <filesystem>

#include "marops/core/error.hpp"

namespace marops::fmi {

namespace fs = std::filesystem;

Library::Library(const std::string& path, const std::string& fmu_file) : path_(path), fmu_file_(fmu_file) {
  handle_ = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle_) {
    const char* why = dlerror();
    throw_config(fmu_file + ": cannot load its binary " + fs::path(path).filename().string() + " (" +
                 (why ? why : "unknown reason") + ")");
  }
}

Library::~Library() {
  if (handle_) dlclose(handle_);
}

void* Library::symbol(const char* name) {
  void* s = dlsym(handle_, name);
  if (!s) missing_.push_back(name);
  return s;
}

void Library::bind_accessors(const std::string& prefix, const std::vector<std::string>& type_names, void* getters[],
                             void* setters[]) {
  for (std::size_t i = 0; i < type_names.size(); ++i) {
    if (type_names[i].empty()) continue;
    bind(getters[i], (prefix + "Get" + type_names[i]).c_str());
    bind(setters[i], (prefix + "Set" + type_names[i]).c_str());
  }
}

void Library::require_all() const {
  if (missing_.empty()) return;
  std::string list;
  for (const auto& m : missing_) list += (list.empty() ? "" : ", ") + m;
  throw_config(fmu_file_ + ": its binary " + fs::path(path_).filename().string() + " lacks the function" +
               (missing_.size() > 1 ? "s " : " ") + list + " that the standard requires of a Co-Simulation FMU");
}

std::string binary_path(const std::string& folder, const std::string& platform, const std::string& model_identifier,
                        const std::string& fmu_file) {
  const fs::path binary = fs::path(folder) / "binaries" / platform / (model_identifier + ".so");
  std::error_code ec;
  if (fs::is_regular_file(binary, ec)) return binary.string();
  std::string has;
  for (const auto& entry : fs::directory_iterator(fs::path(folder) / "binaries", ec)) {
    if (!entry.is_directory()) continue;
    std::string files;
    for (const auto& f : fs::directory_iterator(entry.path(), ec)) files += (files.empty() ? "" : " ") + f.path().filename().string();
    has += (has.empty() ? "" : "; ") + entry.path().filename().string() + " (" + (files.empty() ? "empty" : files) + ")";
  }
  throw_config(fmu_file + ": no binary for this platform: expected binaries/" + platform + "/" + model_identifier +
               ".so; the FMU has " + (has.empty() ? std::string("no binaries/ folder (a source-only FMU: build it first)") : "binaries/ for " + has));
}

}  // namespace marops::fmi
