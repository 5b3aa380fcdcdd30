// An FMI 2.0 Co-Simulation FMU behind the core's Component interface.
#include <climits>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>

#include "fmi2_api.hpp"
#include "fmi_components.hpp"
#include "standard_component.hpp"

namespace marops::fmi {

const char* v2::status_name(int status) {
  static const char* names[] = {"fmi2OK", "fmi2Warning", "fmi2Discard", "fmi2Error", "fmi2Fatal", "fmi2Pending"};
  return status >= 0 && status <= 5 ? names[status] : "an unknown fmi2Status";
}

namespace {

// The FMU's logger: the message is a printf format with the rest of the arguments (FMI 2.0.4 section 2.1.5).
void logger(v2::Environment env, v2::String, int status, v2::String category, v2::String message, ...) {
  char text[2048];
  va_list args;
  va_start(args, message);
  std::vsnprintf(text, sizeof text, message ? message : "", args);
  va_end(args);
  static_cast<FmuComponent*>(env)->log(status, category, text);
}

void* allocate(std::size_t count, std::size_t size) { return std::calloc(count, size); }

// A file URI for a folder: "file://" and the absolute path, with bytes outside the unreserved set percent-encoded.
std::string file_uri(const std::string& path) {
  std::string out = "file://";
  for (const unsigned char c : path) {
    if (std::isalnum(c) || c == '/' || c == '-' || c == '_' || c == '.' || c == '~') {
      out += static_cast<char>(c);
    } else {
      char hex[4];
      std::snprintf(hex, sizeof hex, "%%%02X", c);
      out += hex;
    }
  }
  return out;
}

// The getters and setters, by type (their names: "fmi2Get" or "fmi2Set" and the type's).
enum Accessor { reals, integers, booleans, strings, accessor_count };

const StandardNames<char> fmi2_names{"fmi2", "linux64", "fmi2Instantiate",
                                     {"fmi2FreeInstance", "fmi2GetFMUstate", "fmi2SetFMUstate", "fmi2FreeFMUstate",
                                      "fmi2SerializedFMUstateSize", "fmi2SerializeFMUstate", "fmi2DeSerializeFMUstate"}};

class Fmi2Component final : public StandardComponent<char, v2::InstantiateFn> {
 public:
  Fmi2Component(FmuDescription fmu, std::string folder, LogSink log)
      : StandardComponent(std::move(fmu), std::move(folder), std::move(log), fmi2_names) {
    library_.bind(setup_experiment_, "fmi2SetupExperiment");
    library_.bind(enter_initialization_, "fmi2EnterInitializationMode");
    library_.bind_accessors("fmi2", {"Real", "Integer", "Boolean", "String"}, getters_, setters_);
    library_.bind(do_step_, "fmi2DoStep");
    library_.require_all();
    ints_.resize(scratch_size());
    texts_.resize(scratch_size());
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

  void read(FmiType, const std::uint32_t* refs, std::size_t n, double* values, std::size_t) override {
    check(getter<v2::GetRealFn>(reals)(instance_, refs, n, values), "fmi2GetReal");
  }
  void read(FmiType, const std::uint32_t* refs, std::size_t n, std::int64_t* values, std::size_t) override {
    check(getter<v2::GetIntegerFn>(integers)(instance_, refs, n, ints_.data()), "fmi2GetInteger");
    for (std::size_t i = 0; i < n; ++i) values[i] = ints_[i];
  }
  void read(FmiType, const std::uint32_t* refs, std::size_t n, bool* values, std::size_t) override {
    check(getter<v2::GetBooleanFn>(booleans)(instance_, refs, n, ints_.data()), "fmi2GetBoolean");
    for (std::size_t i = 0; i < n; ++i) values[i] = ints_[i] != 0;
  }
  void read(FmiType, const std::uint32_t* refs, std::size_t n, std::string* values, std::size_t) override {
    check(getter<v2::GetStringFn>(strings)(instance_, refs, n, texts_.data()), "fmi2GetString");
    for (std::size_t i = 0; i < n; ++i) values[i] = texts_[i] ? texts_[i] : "";
  }
  void write(FmiType, const std::uint32_t* refs, std::size_t n, const double* values, std::size_t) override {
    check(setter<v2::SetRealFn>(reals)(instance_, refs, n, values), "fmi2SetReal");
  }
  void write(FmiType, const std::uint32_t* refs, std::size_t n, const std::int64_t* values, std::size_t) override {
    for (std::size_t i = 0; i < n; ++i) {
      if (values[i] < INT_MIN || values[i] > INT_MAX) {
        fail("fmi2SetInteger: " + std::to_string(values[i]) + " does not fit an fmi2Integer (32 bits)");
      }
      ints_[i] = static_cast<int>(values[i]);
    }
    check(setter<v2::SetIntegerFn>(integers)(instance_, refs, n, ints_.data()), "fmi2SetInteger");
  }
  void write(FmiType, const std::uint32_t* refs, std::size_t n, const bool* values, std::size_t) override {
    for (std::size_t i = 0; i < n; ++i) ints_[i] = values[i] ? 1 : 0;
    check(setter<v2::SetBooleanFn>(booleans)(instance_, refs, n, ints_.data()), "fmi2SetBoolean");
  }
  void write(FmiType, const std::uint32_t* refs, std::size_t n, const std::string* values, std::size_t) override {
    for (std::size_t i = 0; i < n; ++i) texts_[i] = values[i].c_str();
    check(setter<v2::SetStringFn>(strings)(instance_, refs, n, texts_.data()), "fmi2SetString");
  }

  const char* status_name(int status) const override { return v2::status_name(status); }

 private:
  template <class Fn>
  Fn getter(Accessor a) const {
    return reinterpret_cast<Fn>(getters_[a]);
  }
  template <class Fn>
  Fn setter(Accessor a) const {
    return reinterpret_cast<Fn>(setters_[a]);
  }

  v2::SetupExperimentFn setup_experiment_ = nullptr;
  v2::InstanceFn enter_initialization_ = nullptr;
  void* getters_[accessor_count] = {};
  void* setters_[accessor_count] = {};
  v2::DoStepFn do_step_ = nullptr;
  v2::Callbacks callbacks_{};
  std::vector<int> ints_;
  std::vector<v2::String> texts_;
};

}  // namespace

std::unique_ptr<Component> make_fmi2_component(FmuDescription fmu, const std::string& folder, LogSink log) {
  return std::make_unique<Fmi2Component>(std::move(fmu), folder, std::move(log));
}

}  // namespace marops::fmi
