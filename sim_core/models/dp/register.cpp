#include "marops/models/dp/allocator.hpp"
#include "marops/models/dp/dp_controller.hpp"
#include "marops/models/dp/passive_observer.hpp"
#include "marops/models/dp/waypoint_provider.hpp"
#include "marops/models/register.hpp"

namespace marops::models {

void register_dp_models(ComponentRegistry& registry) {
  registry.add<NonlinearPassiveObserver>("NonlinearPassiveObserver",
               "passive nonlinear DP observer with wave filtering (Fossen & Strand 1999)");
  registry.add<DPController>("DPController", "nonlinear PID DP controller with a third-order reference model");
  registry.add<WaypointProvider>("WaypointProvider", "DP set-point: station keeping or a waypoint list");
  registry.add<Allocator>("Allocator", "thrust allocation for two azimuths and a tunnel thruster");
}

}  // namespace marops::models
