#include <memory>

#include "marops/models/dp/allocator.hpp"
#include "marops/models/dp/dp_controller.hpp"
#include "marops/models/dp/passive_observer.hpp"
#include "marops/models/dp/waypoint_provider.hpp"
#include "marops/models/register.hpp"

namespace marops::models {

void register_dp_models(ComponentRegistry& registry) {
  registry.add("NonlinearPassiveObserver", [] { return std::make_unique<NonlinearPassiveObserver>(); },
               "passive nonlinear DP observer with wave filtering (Fossen & Strand 1999)");
  registry.add("DPController", [] { return std::make_unique<DPController>(); },
               "nonlinear PID DP controller with a third-order reference model");
  registry.add("WaypointProvider", [] { return std::make_unique<WaypointProvider>(); },
               "DP set-point: station keeping or a waypoint list");
  registry.add("Allocator", [] { return std::make_unique<Allocator>(); },
               "thrust allocation for two azimuths and a tunnel thruster");
}

}  // namespace marops::models
