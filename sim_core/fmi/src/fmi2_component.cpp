// An FMI 2.0 Co-Simulation FMU behind the core's Component interface.
#include <cstdarg>
#include <cstdlib>

#include "fmi2_api.hpp"
#include "file_uri.hpp"
#include "fmi_components.hpp"
#include "scalar_component.hpp"

namespace marops::fmi {

const char* v2::status_name(int status) {
  static const char* names[] = {"fmi2OK", "fmi2Warning", "fmi2Discard", "fmi2Error", "fmi2Fatal", "fmi2Pending"};
  return status >= 0 && status <= 5 ? names[status] : "an unknown fmi2Status";
}

namespace {

// The FMU's logger: the message is a printf format with the rest of the arguments (FMI 2.0.4 section 2.1.5).
void logger(v2::Environment env, v2::String, int status, v2::String category, v2::String message, ...) {
  va_list args;
  va_start(args, message);
  static_cast<FmuComponent*>(env)->log_format(status, category, message, args);
  va_end(args);
}

void* allocate(std::size_t count, std::size_t size) { return std::calloc(count, size); }

const StandardNames<char> fmi2_names{"linux64", "fmi2Instantiate", "fmi2ExitInitializationMode", "fmi2Terminate",
                                     {"fmi2FreeInstance", "fmi2GetFMUstate", "fmi2SetFMUstate", "fmi2FreeFMUstate",
                                      "fmi2SerializedFMUstateSize", "fmi2SerializeFMUstate", "fmi2DeSerializeFMUstate"},
                                     &v2::status_name, "fmi2"};

class Fmi2Component final : public ScalarComponent<v2::Boolean, v2::InstantiateFn> {
 public:
  Fmi2Component(FmuDescription fmu, std::string folder, LogSink log)
      : ScalarComponent(std::move(fmu), std::move(folder), std::move(log), fmi2_names) {
    library_.bind(setup_experiment_, "fmi2SetupExperiment");
    library_.bind(enter_initialization_, "fmi2EnterInitializationMode");
    library_.bind(do_step_, "fmi2DoStep");
    library_.require_all();
  }

 protected:
  void fmu_instantiate(const std::string& resources, double start, double stop, bool stop_defined,
                       double tolerance) override {
    callbacks_ = {&logger, &allocate, &std::free, nullptr, static_cast<FmuComponent*>(this)};
    instance_ = instantiate_(instance().c_str(), v2::co_simulation, fmu().token.c_str(), file_uri(resources).c_str(),
                             &callbacks_, 0, 0);
    if (!instance_) fail("fmi2Instantiate returned no instance");
    check(setup_experiment_(instance_, 1, tolerance, start, stop_defined ? 1 : 0, stop), "fmi2SetupExperiment");
    check(enter_initialization_(instance_), "fmi2EnterInitializationMode");
  }
  void fmu_step(double t, double dt) override { check(do_step_(instance_, t, dt, 1), "fmi2DoStep"); }

 private:
  v2::SetupExperimentFn setup_experiment_ = nullptr;
  v2::InstanceFn enter_initialization_ = nullptr;
  v2::DoStepFn do_step_ = nullptr;
  v2::Callbacks callbacks_{};
};

}  // namespace

std::unique_ptr<Component> make_fmi2_component(FmuDescription fmu, const std::string& folder, LogSink log) {
  return std::make_unique<Fmi2Component>(std::move(fmu), folder, std::move(log));
}

}  // namespace marops::fmi
