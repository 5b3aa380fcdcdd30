#pragma once
// FMU import: an FMI 2.0 or 3.0 Co-Simulation FMU as a marops Component, run in this process.
//
//   auto c = marops::fmi::import_fmu("fmus/Drive.fmu");   // validated, extracted (cached), binary loaded
//
// The FMU is unzipped once into a cache folder keyed by its content (cache_key), reused while present; extraction
// goes to a temporary folder renamed into place, so concurrent runs never see a half-extracted FMU. Variables map
// onto the core's model (docs/fmi.md): floats as real, integers and enumerations as integer, booleans as boolean,
// strings and binaries (as hex text) as string; FMI 3 arrays as name[1]..name[n].
// Time: the core's integer nanoseconds t_ns pass to the FMU as t_ns * 1e-9 s (the nearest double).
#include <functional>
#include <memory>
#include <string>

#include "marops/core/component.hpp"

namespace marops::fmi {

// One message of an FMU's logger: its instance name, category and status (ok, warning, discard, error, fatal).
struct LogRecord {
  std::string instance;
  std::string category;
  std::string status;
  std::string message;
};
using LogSink = std::function<void(const LogRecord&)>;

struct ImportOptions {
  std::string cache_directory;  // empty: default_cache_directory()
  LogSink log;                  // empty: each record to stderr as "fmu <instance> [<category>] <status>: <message>"
};

// $XDG_CACHE_HOME/marops/fmu, else $HOME/.cache/marops/fmu, else <system temp>/marops-fmu.
std::string default_cache_directory();

// The FMU file's content key: FNV-1a 64 of its bytes in hex, a dash and its size ("3f0c...-48544"). Not a
// cryptographic hash: it tells versions of a file apart, it does not defend against a forged FMU.
std::string cache_key(const std::string& fmu_path);

// Opens, validates and loads an FMU. Throws Error(config) naming the file and what was expected (docs/fmi.md lists
// every check), Error(io) when the file cannot be read or the cache cannot be written.
std::unique_ptr<Component> import_fmu(const std::string& fmu_path, const ImportOptions& options = {});

}  // namespace marops::fmi
