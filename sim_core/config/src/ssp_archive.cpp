#include "ssp_archive.hpp"

#include <filesystem>
#include <fstream>

#include "marops/core/error.hpp"
#include "marops/fmi/archive.hpp"
#include "marops/fmi/fmu.hpp"

namespace marops::config::ssp {

namespace fs = std::filesystem;

std::string extract_ssp(const std::string& ssp_path, const std::string& cache_directory) {
  std::ifstream in(ssp_path, std::ios::binary);
  std::error_code ec;
  if (!in || !fs::is_regular_file(ssp_path, ec)) throw Error(ErrorCategory::io, ssp_path + ": cannot read the SSP file");
  char magic[4] = {};
  in.read(magic, 4);
  if (in.gcount() != 4 || magic[0] != 'P' || magic[1] != 'K') {
    throw_config(ssp_path + ": not a zip archive; an .ssp is a zip file with SystemStructure.ssd at its root (and the "
                 "FMUs, .ssv and .ssm files it names, usually under resources/)");
  }
  const std::string folder =
      fmi::extract_fmu(ssp_path, cache_directory.empty() ? fmi::default_cache_directory() : cache_directory);
  const fs::path ssd = fs::path(folder) / "SystemStructure.ssd";
  if (!fs::is_regular_file(ssd, ec)) {
    throw_config(ssp_path + ": no SystemStructure.ssd at the root of the archive (an .ssp carries its system structure there)");
  }
  return ssd.string();
}

}  // namespace marops::config::ssp
