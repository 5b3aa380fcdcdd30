#include "paths.hpp"

namespace marops::config {

namespace fs = std::filesystem;

std::string path_relative_to(const fs::path& target, const fs::path& folder) {
  const fs::path normal = target.lexically_normal();
  const fs::path base = folder.empty() ? fs::path(".") : folder.lexically_normal();
  if (normal.is_absolute() == base.is_absolute()) {
    // Empty when there is no lexical way (a folder that climbs out, "../x", further than the target does).
    const fs::path relative = normal.lexically_relative(base);
    if (!relative.empty()) return relative.generic_string();
  }
  return normal.is_absolute() ? normal.generic_string() : fs::absolute(normal).lexically_normal().generic_string();
}

}  // namespace marops::config
