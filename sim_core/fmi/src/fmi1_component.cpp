// An FMI 1.0 Co-Simulation FMU behind the core's Component interface. Its functions carry the model identifier as a
// prefix ("Dahlquist_fmiDoStep"), and its binary stands in binaries/linux64 as for FMI 2. setup instantiates the
// slave (fmiInstantiateSlave with the file URI of the extracted FMU as fmuLocation); the scenario's parameters and
// start values are then set; initialize calls fmiInitializeSlave with the start and stop time. FMI 1.0 has no
// initialization mode in which values can be read, and no FMU state to get or set.
#include <cstdarg>
#include <cstdlib>
#include <iostream>
#include <mutex>
#include <unordered_map>

#include "file_uri.hpp"
#include "fmi1_api.hpp"
#include "fmi_components.hpp"
#include "scalar_component.hpp"

namespace marops::fmi {

const char* v1::status_name(int status) {
  static const char* names[] = {"fmiOK", "fmiWarning", "fmiDiscard", "fmiError", "fmiFatal", "fmiPending"};
  return status >= 0 && status <= 5 ? names[status] : "an unknown fmiStatus";
}

namespace {

// FMI 1.0's logger gets the FMU's instance, not an environment pointer of ours: the components are found by their
// instance (registered once fmiInstantiateSlave has returned it), or, while fmiInstantiateSlave runs, as the one this
// thread is instantiating. A message no component claims goes to standard error.
class Fmi1Instances {
 public:
  void add(void* instance, FmuComponent* component) {
    const std::lock_guard<std::mutex> lock(mutex_);
    by_instance_[instance] = component;
  }
  void remove(void* instance, const FmuComponent* component) {
    const std::lock_guard<std::mutex> lock(mutex_);
    const auto found = by_instance_.find(instance);
    if (found != by_instance_.end() && found->second == component) by_instance_.erase(found);
  }
  FmuComponent* find(void* instance) {
    const std::lock_guard<std::mutex> lock(mutex_);
    const auto found = by_instance_.find(instance);
    return found == by_instance_.end() ? nullptr : found->second;
  }

 private:
  std::mutex mutex_;
  std::unordered_map<void*, FmuComponent*> by_instance_;
};

Fmi1Instances& fmi1_instances() {
  static Fmi1Instances registry;
  return registry;
}
thread_local FmuComponent* fmi1_instantiating = nullptr;

// The FMU's logger: the message is a printf format with the rest of the arguments.
void fmi1_logger(v1::Instance instance, v1::String name, int status, v1::String category, v1::String message, ...) {
  FmuComponent* component = instance ? fmi1_instances().find(instance) : nullptr;
  if (!component) component = fmi1_instantiating;
  va_list args;
  va_start(args, message);
  if (component) {
    component->log_format(status, category, message, args);
  } else {
    char text[2048];
    std::vsnprintf(text, sizeof text, message ? message : "", args);
    std::cerr << "fmu " << (name ? name : "") << " [" << (category ? category : "") << "] " << v1::status_name(status)
              << ": " << text << "\n";
  }
  va_end(args);
}

void* fmi1_allocate(std::size_t count, std::size_t size) { return std::calloc(count, size); }

StandardNames<char> fmi1_names(const std::string& id) {
  const auto name = [&id](const char* f) { return v1::function_name(id, f); };
  return {"linux64",
          name("fmiInstantiateSlave"),
          "",  // fmiInitializeSlave takes the start and stop time: Fmi1Component calls it
          name("fmiTerminateSlave"),
          {name("fmiFreeSlaveInstance"), "", "", "", "", "", ""},
          &v1::status_name,
          name("fmi")};
}

class Fmi1Component final : public ScalarComponent<v1::Boolean, v1::InstantiateFn> {
 public:
  Fmi1Component(FmuDescription fmu, std::string folder, LogSink log, const StandardNames<char>& names)
      : ScalarComponent(std::move(fmu), std::move(folder), std::move(log), names),
        initialize_name_(v1::function_name(this->fmu().model_identifier, "fmiInitializeSlave")),
        do_step_name_(v1::function_name(this->fmu().model_identifier, "fmiDoStep")) {
    library_.bind(initialize_, initialize_name_.c_str());
    library_.bind(do_step_, do_step_name_.c_str());
    library_.require_all();
  }
  ~Fmi1Component() override {
    void* const handle = instance_;
    instance_.free();  // while this component can still take the FMU's last messages
    fmi1_instances().remove(handle, this);
  }

 protected:
  void fmu_instantiate(const std::string&, double start, double stop, bool stop_defined, double) override {
    start_ = start;
    stop_ = stop;
    stop_defined_ = stop_defined;
    const v1::Callbacks callbacks{&fmi1_logger, &fmi1_allocate, &std::free, nullptr};
    fmi1_instantiating = this;
    void* const handle = instantiate_(instance().c_str(), fmu().token.c_str(), file_uri(folder()).c_str(),
                                      fmu().mime_type.c_str(), 0.0, 0, 0, callbacks, 0);
    fmi1_instantiating = nullptr;
    if (!handle) fail(v1::function_name(fmu().model_identifier, "fmiInstantiateSlave") + " returned no instance");
    fmi1_instances().add(handle, this);
    instance_ = handle;
  }
  void fmu_exit_initialization() override {
    check(initialize_(instance_, start_, stop_defined_ ? 1 : 0, stop_), initialize_name_.c_str());
  }
  void fmu_step(double t, double dt) override { check(do_step_(instance_, t, dt, 1), do_step_name_.c_str()); }

 private:
  std::string initialize_name_, do_step_name_;
  v1::InitializeFn initialize_ = nullptr;
  v1::DoStepFn do_step_ = nullptr;
  double start_ = 0.0, stop_ = 0.0;
  bool stop_defined_ = false;
};

}  // namespace

std::unique_ptr<Component> make_fmi1_component(FmuDescription fmu, const std::string& folder, LogSink log) {
  const StandardNames<char> names = fmi1_names(fmu.model_identifier);  // before fmu is moved from
  return std::make_unique<Fmi1Component>(std::move(fmu), folder, std::move(log), names);
}

}  // namespace marops::fmi
