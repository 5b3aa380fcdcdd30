#pragma once
// A file URI for a folder, as FMI 1.0 (fmuLocation) and FMI 2.0 (fmuResourceLocation) pass them to an FMU:
// "file://" and the absolute path, with bytes outside the unreserved set (and '/') percent-encoded.
#include <cctype>
#include <cstdio>
#include <string>

namespace marops::fmi {

inline std::string file_uri(const std::string& path) {
  std::string out = "file://";
  for (const unsigned char c : path) {
    if (std::isalnum(c) || c == '/' || c == '-' || c == '_' || c == '.' || c == '~') {
      out += static_cast<char>(c);
    } else {
      char hex[4];
      std::snprintf(hex, sizeof hex, "%%%02X", c);
      out += hex;
    }
  }
  return out;
}

}  // namespace marops::fmi
