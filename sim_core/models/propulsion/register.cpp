#include "marops/models/propulsion/thruster.hpp"
#include "marops/models/propulsion/thruster_drive.hpp"
#include "marops/models/register.hpp"

namespace marops::models {

void register_propulsion_models(ComponentRegistry& registry) {
  registry.add<PMAzimuth>("PMAzimuth", "azimuth thruster: T = rho D^4 K_T n|n| at the azimuth angle");
  registry.add<TunnelThruster>("TunnelThruster", "tunnel thruster: sway thrust rho D^4 K_T n|n|");
  registry.add<ThrusterDrive>("ThrusterDrive",
               "thruster drive: thrust command to shaft speed (first order, rate limit), electrical power");
}

}  // namespace marops::models
