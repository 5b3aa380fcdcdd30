#pragma once
// The fmi2Component of an exported FMU: its instance name, the master's callbacks and the instance; and the report of a
// message through the master's logger (fmi2_functions.cpp, fmi2_unsupported.cpp).
#include <optional>
#include <string>

#include "exported_instance.hpp"
#include "fmi2_api.hpp"

// The FMI functions are the only symbols the module exports (with exports.map).
#define MAROPS_FMI2_EXPORT extern "C" __attribute__((visibility("default")))

namespace v2 = marops::fmi::v2;

namespace marops::fmi_export {

struct Fmu {
  std::string name;
  v2::Callbacks callbacks{};
  std::optional<ExportedInstance> instance;
};

// The message goes to the master's logger, when it gave one (as a "%s" argument: its text is never a format).
inline void report(const Fmu* fmu, int status, const char* category, const std::string& message) {
  if (fmu && fmu->callbacks.logger) {
    fmu->callbacks.logger(fmu->callbacks.environment, fmu->name.c_str(), status, category, "%s", message.c_str());
  }
}

}  // namespace marops::fmi_export
