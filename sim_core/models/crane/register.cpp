#include <memory>

#include "marops/models/crane/compensation.hpp"
#include "marops/models/crane/crane.hpp"
#include "marops/models/register.hpp"

namespace marops::models {

void register_crane_models(ComponentRegistry& registry) {
  registry.add("Crane", [] { return std::make_unique<crane::Crane>(); },
               "Palfinger PK 65002 M knuckle-boom crane with winch, wire and payload");
  registry.add("TipSetPoint", [] { return std::make_unique<crane::TipSetPoint>(); },
               "tip velocity cancelling the vessel-induced tip motion");
  registry.add("TipController", [] { return std::make_unique<crane::TipController>(); },
               "crane actuator speeds from a desired tip velocity (pseudo-inverse)");
  registry.add("AHCController", [] { return std::make_unique<crane::AHCController>(); },
               "winch speed cancelling the tip heave");
}

}  // namespace marops::models
