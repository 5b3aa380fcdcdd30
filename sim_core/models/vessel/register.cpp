#include <memory>

#include "marops/models/register.hpp"
#include "marops/models/vessel/vessel_model.hpp"

namespace marops::models {

void register_vessel_models(ComponentRegistry& registry) {
  registry.add("VesselModel", [] { return std::make_unique<VesselModel>(); },
               "6-DOF vessel (Fossen) in waves, wind and current; R/V Gunnerus by default");
}

}  // namespace marops::models
