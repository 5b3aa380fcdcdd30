#pragma once
// FMU import: an FMI 1.0, 2.0 or 3.0 Co-Simulation FMU as a marops Component, run in this process or, isolated, in a
// child process of its own (the host executable marops-fmu-host, over shared memory: docs/fmi.md, "Isolation").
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

// Where the FMU's code runs: in this process (a crash in it ends the process), or in a child process whose crash,
// abort, exit or hang fails the run and leaves this process running.
enum class Isolation { in_process, process };
const char* to_string(Isolation isolation);  // "in_process", "process"

constexpr double default_timeout_s = 10.0;  // wall-clock time an isolated FMU has for one call
constexpr double max_timeout_s = 86400.0;

struct ImportOptions {
  std::string cache_directory;  // empty: default_cache_directory()
  LogSink log;                  // empty: each record to stderr as "fmu <instance> [<category>] <status>: <message>"
  Isolation isolation = Isolation::in_process;
  double timeout_s = default_timeout_s;  // process isolation: the wall-clock limit of one call (s, > 0)
  std::string host_executable;  // process isolation: empty finds it (MAROPS_FMU_HOST, else next to this program)
};

// $XDG_CACHE_HOME/marops/fmu, else $HOME/.cache/marops/fmu, else <system temp>/marops-fmu.
std::string default_cache_directory();

// The FMU file's content key: FNV-1a 64 of its bytes in hex, a dash and its size ("3f0c...-48544"). Not a
// cryptographic hash: it tells versions of a file apart, it does not defend against a forged FMU.
std::string cache_key(const std::string& fmu_path);

// Opens, validates and loads an FMU. Throws Error(config) naming the file and what was expected (docs/fmi.md lists
// every check), Error(io) when the file cannot be read or the cache cannot be written. With process isolation the
// description is read and the FMU extracted here, the binary is loaded by the child; a failure of the child to load
// it is reported as in-process.
std::unique_ptr<Component> import_fmu(const std::string& fmu_path, const ImportOptions& options = {});

}  // namespace marops::fmi
