#pragma once
// Two scenario sections that move domain choices out of code into scenario data (docs/scenarios.md): the variables
// the marops.v1 `environment` message drives, and the alarms a server raises. Plain data: the scenario loader fills
// them (names checked against the assembled system), the server consumes them.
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

}  // namespace marops
