#pragma once
// What the FMI 2.0 and FMI 3.0 components have alike but for the standard's types and names: the FMU's library (the
// binary for the standard's platform), its instantiate function and its instance (fmu_instance.hpp), bound in that
// order, then the exit from initialization mode and terminate (alike in both: int (*)(instance)), then the state
// functions when the FMU can serialize its state; those two calls, and the saving and restoring of the state. The
// standard's component binds its other functions, then calls library_.require_all().
#include <string>
#include <utility>
#include <vector>

#include "fmu_component.hpp"
#include "fmu_instance.hpp"

namespace marops::fmi {

// A standard's names: the prefix of its functions ("fmi2"), the folder of binaries/ its platform's binary stands in,
// its instantiate function and its instance's functions.
template <class Byte>
struct StandardNames {
  const char* prefix;
  const char* platform;
  const char* instantiate;
  typename FmuInstance<Byte>::Names instance;
};

template <class Byte, class InstantiateFn>
class StandardComponent : public FmuComponent {
 protected:
  StandardComponent(FmuDescription fmu, std::string folder, LogSink log, const StandardNames<Byte>& names)
      : FmuComponent(std::move(fmu), std::move(folder), std::move(log)),
        library_(binary_path(this->folder(), names.platform, this->fmu().model_identifier, this->fmu().file),
                 this->fmu().file),
        instance_(names.instance),
        exit_initialization_name_(std::string(names.prefix) + "ExitInitializationMode"),
        terminate_name_(std::string(names.prefix) + "Terminate") {
    library_.bind(instantiate_, names.instantiate);
    instance_.bind(library_);
    library_.bind(exit_initialization_, exit_initialization_name_.c_str());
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
