// The FMI 2.0 Co-Simulation functions of an exported FMU (docs/fmi.md, "Exporting"), with the C names and signatures
// of the standard (declared in sim_core/fmi/src/fmi2_api.hpp). Each function runs its call on the ExportedInstance
// and turns every exception into fmi2Error, logging its message through the master's logger (category "logError"):
// no exception crosses the C boundary.
#include <cstring>
#include <exception>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>

#include "fmu_handle.hpp"
#include "marops/core/error.hpp"
#include "marops/fmi_export/state_bytes.hpp"

using marops::ComponentState;
using marops::fmi_export::ExportedInstance;
using marops::fmi_export::Fmu;
using marops::fmi_export::report;

namespace {

template <class F>
int guarded(void* c, const char* function, F&& call) {
  Fmu* fmu = static_cast<Fmu*>(c);
  if (!fmu || !fmu->instance) return v2::error;
  try {
    call(*fmu->instance);
    return v2::ok;
  } catch (const std::exception& e) {
    report(fmu, v2::error, "logError", std::string(function) + ": " + e.what());
  } catch (...) {
    report(fmu, v2::error, "logError", std::string(function) + ": an unknown exception");
  }
  return v2::error;
}

// "file:///a/b/resources" (or "file:/a/b", percent-encoded) -> "/a/b/resources".
std::string path_of_uri(const std::string& uri) {
  std::string path = uri;
  if (path.rfind("file://", 0) == 0) path = path.substr(7);
  else if (path.rfind("file:", 0) == 0) path = path.substr(5);
  std::string out;
  for (std::size_t i = 0; i < path.size(); ++i) {
    if (path[i] == '%' && i + 2 < path.size()) {
      out += static_cast<char>(std::stoi(path.substr(i + 1, 2), nullptr, 16));
      i += 2;
    } else {
      out += path[i];
    }
  }
  while (out.size() > 1 && out.back() == '/') out.pop_back();
  return out;
}

std::string file_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) marops::throw_config("cannot read " + path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

MAROPS_FMI2_EXPORT const char* fmi2GetTypesPlatform() { return "default"; }
MAROPS_FMI2_EXPORT const char* fmi2GetVersion() { return "2.0"; }

MAROPS_FMI2_EXPORT void* fmi2Instantiate(const char* name, int kind, const char* guid, const char* resources,
                                         const v2::Callbacks* callbacks, int, int) {
  auto fmu = std::make_unique<Fmu>();
  fmu->name = name ? name : "";
  if (callbacks) fmu->callbacks = *callbacks;
  try {
    if (kind != v2::co_simulation) marops::throw_usage("this FMU is for Co-Simulation only");
    if (!resources) marops::throw_usage("no resource location given");
    const std::string folder = path_of_uri(resources);
    const std::string file = folder + "/marops_component.json";
    marops::fmi_export::ComponentSpec spec = marops::fmi_export::parse_spec(file_text(file), file);
    if (!guid || spec.guid != guid) {
      marops::throw_usage("the guid " + std::string(guid ? guid : "(none)") + " is not this FMU's " + spec.guid);
    }
    fmu->instance.emplace(fmu->name, std::move(spec), folder);
    return fmu.release();
  } catch (const std::exception& e) {
    report(fmu.get(), v2::error, "logError", std::string("fmi2Instantiate: ") + e.what());
  } catch (...) {
    report(fmu.get(), v2::error, "logError", "fmi2Instantiate: an unknown exception");
  }
  return nullptr;
}

MAROPS_FMI2_EXPORT void fmi2FreeInstance(void* c) { delete static_cast<Fmu*>(c); }

MAROPS_FMI2_EXPORT int fmi2SetDebugLogging(void* c, int, std::size_t, const char* const*) {
  return c ? v2::ok : v2::error;
}

MAROPS_FMI2_EXPORT int fmi2SetupExperiment(void* c, int tolerance_defined, double tolerance, double start,
                                           int stop_defined, double stop) {
  return guarded(c, "fmi2SetupExperiment", [&](ExportedInstance& i) {
    i.setup_experiment(tolerance_defined ? std::optional<double>(tolerance) : std::nullopt, start,
                       stop_defined ? std::optional<double>(stop) : std::nullopt);
  });
}

MAROPS_FMI2_EXPORT int fmi2EnterInitializationMode(void* c) {
  return guarded(c, "fmi2EnterInitializationMode", [](ExportedInstance& i) { i.enter_initialization(); });
}
MAROPS_FMI2_EXPORT int fmi2ExitInitializationMode(void* c) {
  return guarded(c, "fmi2ExitInitializationMode", [](ExportedInstance& i) { i.exit_initialization(); });
}
MAROPS_FMI2_EXPORT int fmi2Terminate(void* c) {
  return guarded(c, "fmi2Terminate", [](ExportedInstance& i) { i.terminate(); });
}
MAROPS_FMI2_EXPORT int fmi2Reset(void* c) {
  return guarded(c, "fmi2Reset", [](ExportedInstance& i) { i.reset(); });
}

MAROPS_FMI2_EXPORT int fmi2DoStep(void* c, double t, double h, int) {
  return guarded(c, "fmi2DoStep", [&](ExportedInstance& i) { i.do_step(t, h); });
}

#define MAROPS_FMI2_ACCESSORS(NAME, METHOD, TYPE)                                                                   \
  MAROPS_FMI2_EXPORT int fmi2Get##NAME(void* c, const unsigned int refs[], std::size_t n, TYPE values[]) {         \
    return guarded(c, "fmi2Get" #NAME, [&](ExportedInstance& i) { i.get_##METHOD(refs, n, values); });             \
  }                                                                                                                 \
  MAROPS_FMI2_EXPORT int fmi2Set##NAME(void* c, const unsigned int refs[], std::size_t n, const TYPE values[]) {   \
    return guarded(c, "fmi2Set" #NAME, [&](ExportedInstance& i) { i.set_##METHOD(refs, n, values); });             \
  }
MAROPS_FMI2_ACCESSORS(Real, real, double)
MAROPS_FMI2_ACCESSORS(Integer, integer, int)
MAROPS_FMI2_ACCESSORS(Boolean, boolean, int)
MAROPS_FMI2_ACCESSORS(String, string, v2::String)
#undef MAROPS_FMI2_ACCESSORS

// FMU states are ComponentState objects owned by the instance's caller until fmi2FreeFMUstate.
MAROPS_FMI2_EXPORT int fmi2GetFMUstate(void* c, void** state) {
  return guarded(c, "fmi2GetFMUstate", [&](ExportedInstance& i) {
    if (*state) *static_cast<ComponentState*>(*state) = i.save();
    else *state = new ComponentState(i.save());
  });
}
MAROPS_FMI2_EXPORT int fmi2SetFMUstate(void* c, void* state) {
  return guarded(c, "fmi2SetFMUstate", [&](ExportedInstance& i) {
    if (!state) marops::throw_usage("no state given");
    i.restore(*static_cast<const ComponentState*>(state));
  });
}
MAROPS_FMI2_EXPORT int fmi2FreeFMUstate(void* c, void** state) {
  return guarded(c, "fmi2FreeFMUstate", [&](ExportedInstance&) {
    if (state) {
      delete static_cast<ComponentState*>(*state);
      *state = nullptr;
    }
  });
}
MAROPS_FMI2_EXPORT int fmi2SerializedFMUstateSize(void* c, void* state, std::size_t* size) {
  return guarded(c, "fmi2SerializedFMUstateSize", [&](ExportedInstance&) {
    *size = marops::fmi_export::state_bytes(*static_cast<const ComponentState*>(state)).size();
  });
}
MAROPS_FMI2_EXPORT int fmi2SerializeFMUstate(void* c, void* state, char bytes[], std::size_t size) {
  return guarded(c, "fmi2SerializeFMUstate", [&](ExportedInstance&) {
    const std::vector<char> b = marops::fmi_export::state_bytes(*static_cast<const ComponentState*>(state));
    if (b.size() != size) marops::throw_usage("the buffer holds " + std::to_string(size) + " bytes, the state " +
                                              std::to_string(b.size()));
    std::memcpy(bytes, b.data(), b.size());
  });
}
MAROPS_FMI2_EXPORT int fmi2DeSerializeFMUstate(void* c, const char bytes[], std::size_t size, void** state) {
  return guarded(c, "fmi2DeSerializeFMUstate", [&](ExportedInstance&) {
    ComponentState s = marops::fmi_export::state_from_bytes(bytes, size);
    if (*state) *static_cast<ComponentState*>(*state) = std::move(s);
    else *state = new ComponentState(std::move(s));
  });
}
