#include "marops/models/register.hpp"

namespace marops::models {

void register_all(ComponentRegistry& registry) {
#ifdef MAROPS_HAS_AREA_REFERENCE
  register_reference_models(registry);
#endif
#ifdef MAROPS_HAS_AREA_OCEAN
  register_ocean_models(registry);
#endif
#ifdef MAROPS_HAS_AREA_VESSEL
  register_vessel_models(registry);
#endif
#ifdef MAROPS_HAS_AREA_DP
  register_dp_models(registry);
#endif
#ifdef MAROPS_HAS_AREA_PROPULSION
  register_propulsion_models(registry);
#endif
#ifdef MAROPS_HAS_AREA_POWER
  register_power_models(registry);
#endif
#ifdef MAROPS_HAS_AREA_CRANE
  register_crane_models(registry);
#endif
}

const ComponentRegistry& builtin_registry() {
  static const ComponentRegistry registry = [] {
    ComponentRegistry r;
    register_all(r);
    return r;
  }();
  return registry;
}

}  // namespace marops::models
