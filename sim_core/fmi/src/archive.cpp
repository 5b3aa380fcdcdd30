#include "archive.hpp"

#include <zip.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <random>
#include <vector>

#include "marops/core/error.hpp"
#include "marops/fmi/fmu.hpp"

namespace marops::fmi {

namespace fs = std::filesystem;

namespace {

[[noreturn]] void throw_io(const std::string& m) { throw Error(ErrorCategory::io, m); }

struct ZipCloser {
  void operator()(zip_t* z) const { zip_discard(z); }
};
using Zip = std::unique_ptr<zip_t, ZipCloser>;

Zip open_zip(const std::string& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw_io(path + ": no such FMU file");
  int code = 0;
  zip_t* z = zip_open(path.c_str(), ZIP_RDONLY, &code);
  if (!z) {
    zip_error_t error;
    zip_error_init_with_code(&error, code);
    const std::string why = zip_error_strerror(&error);
    zip_error_fini(&error);
    throw_config(path + ": not a zip archive (" + why + "); an FMU is a zip file with modelDescription.xml at its root");
  }
  return Zip(z);
}

std::string read_entry(zip_t* z, zip_int64_t index, const std::string& path, const std::string& name) {
  zip_stat_t st;
  if (zip_stat_index(z, static_cast<zip_uint64_t>(index), 0, &st) != 0) throw_io(path + ": cannot read " + name);
  std::string data(static_cast<std::size_t>(st.size), '\0');
  zip_file_t* f = zip_fopen_index(z, static_cast<zip_uint64_t>(index), 0);
  if (!f) throw_io(path + ": cannot open " + name + " (" + zip_strerror(z) + ")");
  const zip_int64_t n = data.empty() ? 0 : zip_fread(f, data.data(), data.size());
  zip_fclose(f);
  if (n != static_cast<zip_int64_t>(data.size())) throw_io(path + ": " + name + " is truncated or corrupt");
  return data;
}

bool escapes(const std::string& name) {
  if (name.empty() || name[0] == '/' || name.find('\\') != std::string::npos) return true;
  for (const auto& part : fs::path(name)) {
    if (part == "..") return true;
  }
  return false;
}

}  // namespace

std::string default_cache_directory() {
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) return (fs::path(xdg) / "marops" / "fmu").string();
  if (const char* home = std::getenv("HOME"); home && *home) return (fs::path(home) / ".cache" / "marops" / "fmu").string();
  return (fs::temp_directory_path() / "marops-fmu").string();
}

std::string cache_key(const std::string& fmu_path) {
  std::ifstream in(fmu_path, std::ios::binary);
  if (!in) throw_io(fmu_path + ": cannot read the FMU file");
  std::uint64_t h = 1469598103934665603ull;
  std::uint64_t size = 0;
  std::vector<char> buffer(1 << 16);
  while (in.read(buffer.data(), static_cast<std::streamsize>(buffer.size())) || in.gcount() > 0) {
    const auto n = static_cast<std::size_t>(in.gcount());
    for (std::size_t i = 0; i < n; ++i) {
      h ^= static_cast<unsigned char>(buffer[i]);
      h *= 1099511628211ull;
    }
    size += n;
  }
  char text[32];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(h));
  return std::string(text) + "-" + std::to_string(size);
}

std::string read_model_description(const std::string& fmu_path) {
  const Zip z = open_zip(fmu_path);
  const zip_int64_t index = zip_name_locate(z.get(), "modelDescription.xml", 0);
  if (index < 0) {
    throw_config(fmu_path + ": no modelDescription.xml at the root of the archive (an FMU carries its model "
                 "description there, next to binaries/ and resources/)");
  }
  return read_entry(z.get(), index, fmu_path, "modelDescription.xml");
}

std::string extract_fmu(const std::string& fmu_path, const std::string& cache_directory) {
  const fs::path target = fs::path(cache_directory) / cache_key(fmu_path);
  std::error_code ec;
  if (fs::is_directory(target, ec)) return target.string();
  fs::create_directories(cache_directory, ec);
  if (ec) throw_io(cache_directory + ": cannot create the FMU cache folder (" + ec.message() + ")");
  std::random_device seed;
  const fs::path temporary = target.string() + ".partial-" + std::to_string(seed());
  fs::create_directories(temporary, ec);
  if (ec) throw_io(temporary.string() + ": cannot create (" + ec.message() + ")");
  try {
    const Zip z = open_zip(fmu_path);
    const zip_int64_t n = zip_get_num_entries(z.get(), 0);
    for (zip_int64_t i = 0; i < n; ++i) {
      const std::string name = zip_get_name(z.get(), static_cast<zip_uint64_t>(i), 0);
      if (escapes(name)) throw_config(fmu_path + ": entry '" + name + "' would be written outside the FMU's folder");
      const fs::path out = temporary / name;
      if (name.back() == '/') {
        fs::create_directories(out);
        continue;
      }
      fs::create_directories(out.parent_path());
      const std::string data = read_entry(z.get(), i, fmu_path, name);
      std::ofstream file(out, std::ios::binary);
      file.write(data.data(), static_cast<std::streamsize>(data.size()));
      if (!file) throw_io(out.string() + ": cannot write");
    }
  } catch (...) {
    fs::remove_all(temporary, ec);
    throw;
  }
  fs::rename(temporary, target, ec);
  if (ec) {
    // Another run extracted the same FMU first: use its folder.
    std::error_code ignore;
    fs::remove_all(temporary, ignore);
    if (!fs::is_directory(target, ignore)) throw_io(target.string() + ": cannot move the extracted FMU into place (" + ec.message() + ")");
  }
  return target.string();
}

}  // namespace marops::fmi
