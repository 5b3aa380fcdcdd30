#include "marops/models/register.hpp"

namespace marops::models {

// The ocean is a library used inside the vessel model (waves, current and wind act on the hull there); it registers
// no component of its own.
void register_ocean_models(ComponentRegistry& /*registry*/) {}

}  // namespace marops::models
