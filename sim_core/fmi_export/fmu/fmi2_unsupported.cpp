// The FMI 2.0 Co-Simulation functions an exported FMU has but does not support (its capability flags say so:
// no asynchronous steps, no input or output derivatives, no directional derivatives): each logs why and returns
// fmi2Error, so that a master that binds every function of the standard finds them all.
#include <cstddef>

#include "fmu_handle.hpp"

using marops::fmi_export::Fmu;

namespace {

int unsupported(void* c, const char* function, const char* why) {
  marops::fmi_export::report(static_cast<Fmu*>(c), v2::error, "logError", std::string(function) + ": " + why);
  return v2::error;
}

constexpr const char* synchronous = "steps are synchronous here (fmi2DoStep never returns fmi2Pending)";

}  // namespace

MAROPS_FMI2_EXPORT int fmi2CancelStep(void* c) { return unsupported(c, "fmi2CancelStep", synchronous); }
MAROPS_FMI2_EXPORT int fmi2GetStatus(void* c, int, int*) { return unsupported(c, "fmi2GetStatus", synchronous); }
MAROPS_FMI2_EXPORT int fmi2GetRealStatus(void* c, int, double*) {
  return unsupported(c, "fmi2GetRealStatus", synchronous);
}
MAROPS_FMI2_EXPORT int fmi2GetIntegerStatus(void* c, int, int*) {
  return unsupported(c, "fmi2GetIntegerStatus", synchronous);
}
MAROPS_FMI2_EXPORT int fmi2GetBooleanStatus(void* c, int, int*) {
  return unsupported(c, "fmi2GetBooleanStatus", synchronous);
}
MAROPS_FMI2_EXPORT int fmi2GetStringStatus(void* c, int, const char**) {
  return unsupported(c, "fmi2GetStringStatus", synchronous);
}
MAROPS_FMI2_EXPORT int fmi2SetRealInputDerivatives(void* c, const unsigned int*, std::size_t, const int*,
                                                   const double*) {
  return unsupported(c, "fmi2SetRealInputDerivatives", "canInterpolateInputs is false");
}
MAROPS_FMI2_EXPORT int fmi2GetRealOutputDerivatives(void* c, const unsigned int*, std::size_t, const int*, double*) {
  return unsupported(c, "fmi2GetRealOutputDerivatives", "maxOutputDerivativeOrder is 0");
}
MAROPS_FMI2_EXPORT int fmi2GetDirectionalDerivative(void* c, const unsigned int*, std::size_t, const unsigned int*,
                                                    std::size_t, const double*, double*) {
  return unsupported(c, "fmi2GetDirectionalDerivative", "providesDirectionalDerivative is false");
}
