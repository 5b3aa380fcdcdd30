#include "marops/models/reference/mass_spring_damper.hpp"
#include "marops/models/reference/signal_generator.hpp"
#include "marops/models/register.hpp"

namespace marops::models {

void register_reference_models(ComponentRegistry& registry) {
  registry.add<MassSpringDamper>("MassSpringDamper", "m x'' + c x' + k x = force (reference problem)");
  registry.add<SignalGenerator>("SignalGenerator", "constant, step, ramp or sine source");
}

}  // namespace marops::models
