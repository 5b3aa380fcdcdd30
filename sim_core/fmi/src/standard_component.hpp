#pragma once
// What the FMI 1.0, 2.0 and 3.0 components have alike but for the standard's types and names: the FMU's library (the
// binary for the standard's platform), its instantiate function and its instance (fmu_instance.hpp), bound in that
// order, then the exit from initialization mode (FMI 2 and 3; FMI 1.0 initializes with arguments of its own and
// overrides fmu_exit_initialization) and terminate (alike in all: int (*)(instance)), then the state functions when
// the FMU can serialize its state; those calls, and the saving and restoring of the state. The standard's component
// binds its other functions, then calls library_.require_all().
#include <string>
#include <utility>
#include <vector>

#include "fmu_component.hpp"
#include "fmu_instance.hpp"

namespace marops::fmi {

// A standard's names: the folder of binaries/ its platform's binary stands in, the C names of its instantiate,
// exit-initialization (empty: none) and terminate functions and of its instance's functions, its status names, and
// the prefix of its getters and setters before "Get"/"Set" and the type ("fmi2"; FMI 1.0 "<modelIdentifier>_fmi").
template <class Byte>
struct StandardNames {
  std::string platform;
  std::string instantiate;
  std::string exit_initialization;
  std::string terminate;
  typename FmuInstance<Byte>::Names instance;
  StatusNameFn status_name;
  std::string accessors;
};

template <class Byte, class InstantiateFn>
class StandardComponent : public FmuComponent {
 protected:
  StandardComponent(FmuDescription fmu, std::string folder, LogSink log, const StandardNames<Byte>& names)
      : FmuComponent(std::move(fmu), std::move(folder), std::move(log), names.status_name),
        library_(binary_path(this->folder(), names.platform, this->fmu().model_identifier, this->fmu().file),
                 this->fmu().file),
        instance_(names.instance),
        exit_initialization_name_(names.exit_initialization),
        terminate_name_(names.terminate) {
    library_.bind(instantiate_, names.instantiate.c_str());
    instance_.bind(library_);
    if (!exit_initialization_name_.empty()) library_.bind(exit_initialization_, exit_initialization_name_.c_str());
    library_.bind(terminate_, terminate_name_.c_str());
    if (this->fmu().can_serialize_state) instance_.bind_state(library_);
  }

  void fmu_exit_initialization() override {
    check(exit_initialization_(instance_), exit_initialization_name_.c_str());
  }
  void fmu_terminate() override { check(terminate_(instance_), terminate_name_.c_str()); }
  std::vector<std::uint8_t> fmu_save() override {
    return instance_.save([this](int status, const char* function) { check(status, function); });
  }
  void fmu_restore(const std::vector<std::uint8_t>& bytes) override {
    instance_.restore(bytes, [this](int status, const char* function) { check(status, function); });
  }

  Library library_;
  InstantiateFn instantiate_ = nullptr;
  FmuInstance<Byte> instance_;  // after the library: destroyed first

 private:
  std::string exit_initialization_name_, terminate_name_;
  int (*exit_initialization_)(void* instance) = nullptr;
  int (*terminate_)(void* instance) = nullptr;
};

}  // namespace marops::fmi
