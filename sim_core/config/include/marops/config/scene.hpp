#pragma once
// The scenario's `scene` section (docs/scenarios.md, "Scene"): the hull the server serves for drawing, declared as
// data: an offsets table, the scaling it gets and the vessel instance whose particulars place and scale it and whose
// motion moves it. The particulars are read from that instance's parameters in force (after parameter sets and
// overrides), the same parameter names `marops hydro --scale-to-parameters` reads from a parameter set, so no fact is
// copied into the scene. And the crane the server draws: the instance named, checked for the variables its drawing
// reads.
#include <array>
#include <functional>
#include <string>

#include "marops/config/json_reader.hpp"
#include "marops/core/execution.hpp"
#include "marops/core/scenario_sections.hpp"
#include "marops/core/system.hpp"
#include "marops/models/seakeeping/hull_placement.hpp"

namespace marops::config {

// The vessel parameters (VesselModel names: draught, vcg_rel_bl, lcg_rel_ap, length_between_perpendiculars,
// displaced_volume, waterplane_area, restoring_heave_pitch, water_density, gravity) through `parameter(name)`, which
// throws naming where a value is missing.
models::seakeeping::VesselParticulars vessel_particulars(const std::function<double(const std::string&)>& parameter);

// "scene.hull": reads the offsets file (relative to `directory`), places and scales it with the particulars of the
// named instance of the assembled (not yet initialized) execution, and meshes it in that instance's body axes.
// Errors name the JSON path (and the file for a malformed table).
SceneHull parse_scene_hull(const JsonReader& hull, const Execution& execution, const std::string& directory);

// The variables a scene crane is drawn from, under its instance ("<instance>.<name>"; docs/models/crane.md,
// "Kinematics"), in this order: the joints (slew, main boom, outer boom angles, telescope extension), the mount and the
// vessel CG it is told (rel AP/CL/BL), the tip and payload positions (NED), the link dimensions a, b, c, l0..l3.
inline constexpr std::array<const char*, 23> scene_crane_variables{
    "slewAngle",         "mainBoomAngle",     "outerBoomAngle",    "telescopeExtension", "input_x_rel_ap",
    "input_y_rel_cl",    "input_z_rel_bl",    "input_cg_x_rel_ap", "input_cg_y_rel_cl",  "input_cg_z_rel_bl",
    "tipPosition[1]",    "tipPosition[2]",    "tipPosition[3]",    "loadPosition[1]",    "loadPosition[2]",
    "loadPosition[3]",   "a",                 "b",                 "c",                  "l0",
    "l1",                "l2",                "l3"};

// "scene.crane": {"instance": NAME, "description"?}. The instance must exist and have every scene_crane_variables
// entry; errors name the JSON path and the first variable missing.
SceneCrane parse_scene_crane(const JsonReader& crane, const System& system);

}  // namespace marops::config
