#pragma once
// The FMI 3.0 Co-Simulation functions marops calls, declared from the function signatures of the FMI 3.0.1
// standard (sections 2.2 and 4). The C names and the argument order are the ABI; everything else is ours.
// FMI 3 types: fmi3Boolean is C bool, fmi3Byte unsigned char, fmi3Binary const unsigned char*, strings const char*.
#include <cstddef>
#include <cstdint>

namespace marops::fmi::v3 {

using Instance = void*;     // fmi3Instance
using Environment = void*;  // fmi3InstanceEnvironment
using State = void*;        // fmi3FMUState
using ValueRef = std::uint32_t;
using String = const char*;
using Binary = const std::uint8_t*;

enum Status : int { ok = 0, warning = 1, discard = 2, error = 3, fatal = 4 };

extern "C" {
using LogMessageFn = void (*)(Environment env, int status, String category, String message);
using IntermediateUpdateFn = void (*)(Environment env, double time, bool set_requested, bool get_allowed,
                                      bool step_finished, bool can_return_early, bool* early_return_requested,
                                      double* early_return_time);
using InstantiateFn = Instance (*)(String instance, String token, String resource_path, bool visible, bool logging_on,
                                   bool event_mode_used, bool early_return_allowed, const ValueRef required[],
                                   std::size_t n_required, Environment env, LogMessageFn log,
                                   IntermediateUpdateFn intermediate_update);
using FreeInstanceFn = void (*)(Instance);
using SetDebugLoggingFn = int (*)(Instance, bool logging_on, std::size_t n, const String categories[]);
using EnterInitializationFn = int (*)(Instance, bool tolerance_defined, double tolerance, double start_time,
                                      bool stop_time_defined, double stop_time);
using InstanceFn = int (*)(Instance);  // exit initialization mode, terminate
}
// fmi3Get<T> / fmi3Set<T> for the numeric types and strings: (instance, refs, n_refs, values, n_values).
template <class T>
using GetFn = int (*)(Instance, const ValueRef refs[], std::size_t n_refs, T values[], std::size_t n_values);
template <class T>
using SetFn = int (*)(Instance, const ValueRef refs[], std::size_t n_refs, const T values[], std::size_t n_values);
extern "C" {
using GetBinaryFn = int (*)(Instance, const ValueRef refs[], std::size_t n_refs, std::size_t sizes[], Binary values[],
                            std::size_t n_values);
using SetBinaryFn = int (*)(Instance, const ValueRef refs[], std::size_t n_refs, const std::size_t sizes[],
                            const Binary values[], std::size_t n_values);
using GetStateFn = int (*)(Instance, State* state);
using SetStateFn = int (*)(Instance, State state);
using FreeStateFn = int (*)(Instance, State* state);
using StateSizeFn = int (*)(Instance, State state, std::size_t* size);
using SerializeFn = int (*)(Instance, State state, std::uint8_t bytes[], std::size_t size);
using DeserializeFn = int (*)(Instance, const std::uint8_t bytes[], std::size_t size, State* state);
using DoStepFn = int (*)(Instance, double current_time, double step, bool no_set_state_prior, bool* event_needed,
                         bool* terminate, bool* early_return, double* last_successful_time);
}

const char* status_name(int status);

}  // namespace marops::fmi::v3
