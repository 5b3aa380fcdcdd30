#include "marops/config/scene.hpp"

#include <filesystem>

#include "marops/core/error.hpp"
#include "marops/models/seakeeping/hull_mesh.hpp"
#include "marops/models/seakeeping/hydrostatics.hpp"

namespace marops::config {

namespace fs = std::filesystem;
namespace sk = models::seakeeping;

sk::VesselParticulars vessel_particulars(const std::function<double(const std::string&)>& parameter) {
  sk::VesselParticulars v;
  v.draught_m = parameter("draught");
  v.kg_m = parameter("vcg_rel_bl");
  v.lcg_rel_ap_m = parameter("lcg_rel_ap");
  v.length_between_perpendiculars_m = parameter("length_between_perpendiculars");
  v.displaced_volume_m3 = parameter("displaced_volume");
  v.waterplane_area_m2 = parameter("waterplane_area");
  v.restoring_heave_pitch_n = parameter("restoring_heave_pitch");
  v.water_density_kg_m3 = parameter("water_density");
  v.gravity_m_s2 = parameter("gravity");
  return v;
}

namespace {

// The value in force of a real parameter of `instance`; fails at `where` naming what is missing.
double instance_parameter(const Execution& execution, const JsonReader& where, const std::string& instance,
                          const std::string& name) {
  const System& system = execution.system();
  const std::string full = instance + "." + name;
  VariableHandle h;
  try {
    h = system.resolve(full);
  } catch (const Error&) {
    where.fail("instance '" + instance + "' has no parameter '" + name +
               "' (the scene hull is placed and scaled by the vessel's draught, vcg_rel_bl, lcg_rel_ap, "
               "length_between_perpendiculars, displaced_volume, waterplane_area, restoring_heave_pitch, "
               "water_density and gravity)");
  }
  if (h.type != VariableType::real || h.causality != Causality::parameter)
    where.fail("'" + full + "' is a " + to_string(h.causality) + " " + to_string(h.type) +
               ", expected a real parameter");
  return execution.get_real(h);
}

}  // namespace

SceneHull parse_scene_hull(const JsonReader& section, const Execution& execution, const std::string& directory) {
  section.allow_keys({"offsets", "instance", "scaling", "description"});
  SceneHull out;
  const JsonReader offsets = section.at("offsets");
  out.offsets_file = offsets.string("an offsets table file (CSV, relative to the scenario)");
  const JsonReader instance = section.at("instance");
  out.instance = instance.string("the vessel instance whose motion moves the hull");
  if (!execution.system().has_instance(out.instance)) instance.fail("no instance '" + out.instance + "'");
  out.scaling = "proportional";
  sk::ScalingMode mode = sk::ScalingMode::proportional;
  bool scale = true;
  if (const auto s = section.find("scaling")) {
    out.scaling = s->string("\"proportional\", \"beam_preserving\" or \"none\"");
    if (out.scaling == "beam_preserving") mode = sk::ScalingMode::beam_preserving;
    else if (out.scaling == "none") scale = false;
    else if (out.scaling != "proportional")
      s->expected("\"proportional\", \"beam_preserving\" or \"none\"", JsonProblem::out_of_range);
  }

  const sk::VesselParticulars vessel = vessel_particulars(
      [&](const std::string& name) { return instance_parameter(execution, instance, out.instance, name); });
  const fs::path path = fs::path(directory) / out.offsets_file;
  sk::HullOffsets raw;
  try {
    raw = sk::read_hull_offsets_csv(path.string());
  } catch (const Error& e) {
    throw Error(e.category(), offsets.where() + ": " + e.what());
  }
  try {
    const sk::HullPlacement place = sk::place_hull(raw, vessel);
    const sk::HullOffsets hull =
        scale ? sk::scale_hull_to_targets(raw, place.targets, mode).hull : sk::with_waterline(raw, place.draught_m);
    const sk::HullMesh mesh = sk::to_body_axes(sk::hull_mesh(hull), place.cg_from_aft_end_m(), place.kg_m);
    out.draught_m = place.draught_m;
    out.waterline_z_m = place.kg_m - place.draught_m;
    out.vertices.reserve(mesh.vertices.size());
    for (const auto& v : mesh.vertices) out.vertices.push_back({v.x(), v.y(), v.z()});
    out.triangles = mesh.triangles;
  } catch (const Error& e) {
    section.fail(std::string(e.what()) + " (offsets " + path.string() + ", particulars of '" + out.instance + "')");
  }
  return out;
}

SceneCrane parse_scene_crane(const JsonReader& section, const System& system) {
  section.allow_keys({"instance", "description"});
  SceneCrane out;
  const JsonReader instance = section.at("instance");
  out.instance = instance.string("the crane instance the server draws");
  if (!system.has_instance(out.instance)) instance.fail("no instance '" + out.instance + "'");
  for (const char* name : scene_crane_variables) {
    try {
      system.resolve(out.instance + "." + name);
    } catch (const Error&) {
      instance.fail("instance '" + out.instance + "' has no variable '" + name +
                    "' (a scene crane is drawn from its joints, mount, tip and payload positions and link dimensions: "
                    "docs/models/crane.md, \"Kinematics\")");
    }
  }
  return out;
}

}  // namespace marops::config
