#pragma once
// The FMI 1.0 Co-Simulation functions marops calls, declared from the function signatures of the FMI 1.0 for
// Co-Simulation standard (2010, section 3.3 and its fmiFunctions/fmiPlatformTypes). The C names and the argument
// order are the ABI; everything else is ours. Each function's C name is the FMU's modelIdentifier, an underscore
// and the standard's name: "<modelIdentifier>_fmiDoStep" (function_name below).
// FMI 1.0 scalar types ("standard32"): fmiReal is double, fmiInteger int, fmiBoolean char (0 false), fmiString
// const char*. The callbacks carry no environment pointer: the logger gets the FMU's instance (fmiComponent).
#include <cstddef>
#include <string>

namespace marops::fmi::v1 {

using Instance = void*;  // fmiComponent
using ValueRef = unsigned int;
using Boolean = char;
using String = const char*;

enum Status : int { ok = 0, warning = 1, discard = 2, error = 3, fatal = 4, pending = 5 };

// The mime type of an FMU whose binary is the slave (CoSimulation_StandAlone); a CoSimulation_Tool names its own.
constexpr const char* standalone_mime_type = "application/x-fmu-sharedlibrary";

extern "C" {
using LoggerFn = void (*)(Instance instance, String instance_name, int status, String category, String message, ...);
using AllocateFn = void* (*)(std::size_t count, std::size_t size);
using FreeFn = void (*)(void* memory);
using StepFinishedFn = void (*)(Instance instance, int status);
}

// fmiCallbackFunctions, member for member. fmiInstantiateSlave takes it by value.
struct Callbacks {
  LoggerFn logger;
  AllocateFn allocate;
  FreeFn free;
  StepFinishedFn step_finished;  // null: the master calls fmiDoStep synchronously
};

extern "C" {
using InstantiateFn = Instance (*)(String instance_name, String guid, String fmu_location, String mime_type,
                                   double timeout_ms, Boolean visible, Boolean interactive, Callbacks callbacks,
                                   Boolean logging_on);
using InitializeFn = int (*)(Instance, double start_time, Boolean stop_time_defined, double stop_time);
using InstanceFn = int (*)(Instance);  // terminate, reset
using FreeInstanceFn = void (*)(Instance);
// The getters and setters of Real, Integer, Boolean and String: scalar_component.hpp.
using DoStepFn = int (*)(Instance, double current_time, double step, Boolean new_step);
}

// "<model_identifier>_<name>", the C name of the standard's function `name` in the FMU's binary.
inline std::string function_name(const std::string& model_identifier, const char* name) {
  return model_identifier + "_" + name;
}

const char* status_name(int status);

}  // namespace marops::fmi::v1
