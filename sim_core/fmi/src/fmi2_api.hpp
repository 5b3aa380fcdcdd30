#pragma once
// The FMI 2.0 Co-Simulation functions marops calls, declared from the function signatures of the FMI 2.0.4
// standard (section 2.1 and 4.2). The C names and the argument order are the ABI; everything else is ours.
// FMI 2 scalar types: fmi2Real is double, fmi2Integer and fmi2Boolean are int (0 false), strings are const char*.
#include <cstddef>

namespace marops::fmi::v2 {

using Instance = void*;     // fmi2Component
using Environment = void*;  // fmi2ComponentEnvironment
using State = void*;        // fmi2FMUstate
using ValueRef = unsigned int;
using Boolean = int;
using String = const char*;

enum Status : int { ok = 0, warning = 1, discard = 2, error = 3, fatal = 4, pending = 5 };
enum InstanceKind : int { model_exchange = 0, co_simulation = 1 };

extern "C" {
using LoggerFn = void (*)(Environment env, String instance, int status, String category, String message, ...);
using AllocateFn = void* (*)(std::size_t count, std::size_t size);
using FreeFn = void (*)(void* memory);
using StepFinishedFn = void (*)(Environment env, int status);
}

// fmi2CallbackFunctions, member for member.
struct Callbacks {
  LoggerFn logger;
  AllocateFn allocate;
  FreeFn free;
  StepFinishedFn step_finished;
  Environment environment;
};

extern "C" {
using InstantiateFn = Instance (*)(String instance, int kind, String guid, String resource_uri, const Callbacks* callbacks,
                                   Boolean visible, Boolean logging_on);
using FreeInstanceFn = void (*)(Instance);
using SetDebugLoggingFn = int (*)(Instance, Boolean logging_on, std::size_t n, const String categories[]);
using SetupExperimentFn = int (*)(Instance, Boolean tolerance_defined, double tolerance, double start_time,
                                  Boolean stop_time_defined, double stop_time);
using InstanceFn = int (*)(Instance);  // enter/exit initialization mode, terminate, reset
// The getters and setters of Real, Integer, Boolean and String: scalar_component.hpp.
using GetStateFn = int (*)(Instance, State* state);
using SetStateFn = int (*)(Instance, State state);
using FreeStateFn = int (*)(Instance, State* state);
using StateSizeFn = int (*)(Instance, State state, std::size_t* size);
using SerializeFn = int (*)(Instance, State state, char bytes[], std::size_t size);
using DeserializeFn = int (*)(Instance, const char bytes[], std::size_t size, State* state);
using DoStepFn = int (*)(Instance, double current_time, double step, Boolean no_set_state_prior);
}

const char* status_name(int status);

}  // namespace marops::fmi::v2
