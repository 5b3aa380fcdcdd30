#pragma once
// Scenario sections that move domain choices out of code into scenario data (docs/scenarios.md): the variables the
// marops.v1 `environment` message drives, the alarms a server raises and the hull the server serves for drawing.
// Plain data: the scenario loader fills them (names checked against the assembled system), the server consumes them.
#include <array>
#include <string>
#include <vector>

namespace marops {

struct EnvironmentBinding {  // one field of the marops.v1 `environment` message
  std::string field;         // protocol field name, e.g. "wave_height_m" (as the protocol decoder names it)
  std::string variable;      // full variable name it sets, e.g. "vessel.wave_height"
};

struct AlarmSpec {
  std::string name;                    // "roll_limit"; unique in the scenario
  std::vector<std::string> variables;  // full names: one for measure value/abs, four (x1, y1, x2, y2) for distance
  enum class Measure { value, abs, distance } measure = Measure::value;  // distance = hypot(x1 - x2, y1 - y2)
  enum class Condition { above, below } condition = Condition::above;
  double threshold = 0.0;   // SI, in `unit`
  double hysteresis = 0.0;  // >= 0; raised past threshold, cleared only back past threshold -/+ hysteresis
  std::string unit;         // of threshold and the measured value ("rad", "m", "W", "1")
  std::string message;      // human text, e.g. "roll beyond limit"
};

// The scene's hull (`scene.hull`): a closed triangle mesh in the body axes of the instance whose motion moves it
// (x forward, y to starboard, z down, origin at its centre of gravity; metres), computed once at load.
struct SceneHull {
  std::string instance;      // e.g. "vesselModel": its <instance>.cgShipMotion pose places the mesh
  std::string offsets_file;  // the offsets table, as the scenario names it
  std::string scaling;       // "proportional", "beam_preserving" or "none"
  double draught_m = 0.0;
  double waterline_z_m = 0.0;  // the design waterline in the body axes (KG - draught; the sea surface at rest)
  std::vector<std::array<double, 3>> vertices;
  std::vector<std::array<int, 3>> triangles;  // (b - a) x (c - a) points out of the hull
};

// The scene's crane (`scene.crane`): the instance whose joints, tip and payload the server draws (its frames and
// links, docs/foxglove.md); checked at load to have every variable that drawing reads (config/scene.hpp).
struct SceneCrane {
  std::string instance;  // e.g. "crane"
};

}  // namespace marops
