#pragma once
// One exception type with a category. Inside the core everything throws marops::Error; at the boundaries (CLI exit code,
// protocol error message) the category becomes a code.
#include <stdexcept>
#include <string>
#include <utility>

namespace marops {

enum class ErrorCategory {
  config,     // scenario / system structure / parameters: found at assembly, never mid-run
  model,      // a component refused a value or faulted while stepping
  solver,     // CVODE failure: names component, time and flag
  io,         // files
  usage,      // wrong call order or arguments to the API
};

const char* to_string(ErrorCategory category);

class Error : public std::runtime_error {
 public:
  Error(ErrorCategory category, const std::string& message) : std::runtime_error(message), category_(category) {}
  ErrorCategory category() const noexcept { return category_; }

 private:
  ErrorCategory category_;
};

// A parameter a component refused at initialization (NativeComponent::fail_parameter): a configuration error that also
// names the instance and the parameter, so that the layer which applied the value can name where it came from.
class ParameterError : public Error {
 public:
  ParameterError(const std::string& message, std::string instance, std::string parameter)
      : Error(ErrorCategory::config, message), instance_(std::move(instance)), parameter_(std::move(parameter)) {}
  const std::string& instance() const noexcept { return instance_; }
  const std::string& parameter() const noexcept { return parameter_; }  // as the model names it ("m", "init[2]")

 private:
  std::string instance_;
  std::string parameter_;
};

[[noreturn]] inline void throw_config(const std::string& m) { throw Error(ErrorCategory::config, m); }
[[noreturn]] inline void throw_model(const std::string& m) { throw Error(ErrorCategory::model, m); }
[[noreturn]] inline void throw_usage(const std::string& m) { throw Error(ErrorCategory::usage, m); }

}  // namespace marops
