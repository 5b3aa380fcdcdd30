#include "marops/models/power/power_plant.hpp"
#include "marops/models/register.hpp"

namespace marops::models {

void register_power_models(ComponentRegistry& registry) {
  registry.add<PowerPlant>("PowerPlant",
               "gensets on a common bus: swing equation, droop, available power and thrust limitation");
}

}  // namespace marops::models
