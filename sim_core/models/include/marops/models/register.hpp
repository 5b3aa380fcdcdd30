#pragma once
// Registration of the native component types. Each model area defines its own register_<area>_models; register_all
// calls every area that is built.
#include "marops/core/registry.hpp"

namespace marops::models {

void register_all(ComponentRegistry& registry);

void register_reference_models(ComponentRegistry& registry);   // MassSpringDamper, SignalGenerator
void register_ocean_models(ComponentRegistry& registry);       // (ocean is used inside the vessel; may register none)
void register_vessel_models(ComponentRegistry& registry);      // VesselModel
void register_dp_models(ComponentRegistry& registry);          // NonlinearPassiveObserver, DPController, ...
void register_propulsion_models(ComponentRegistry& registry);  // PMAzimuth, TunnelThruster, ThrusterDrive
void register_power_models(ComponentRegistry& registry);       // PowerPlant
void register_crane_models(ComponentRegistry& registry);       // Crane, TipSetPoint, TipController, AHCController

// A registry with every built-in type (built once, read-only afterwards).
const ComponentRegistry& builtin_registry();

}  // namespace marops::models
