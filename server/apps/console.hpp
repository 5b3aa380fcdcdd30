#pragma once
// `marops console`: a simulated hardware joystick console for hardware-in-the-loop tests. It takes the control lease,
// sends set-points (craneSetPoint1[1..4] and winchSetPoint by default) at a fixed rate from a time-stamped profile or
// from the keyboard, which also keeps the dead-man alive, and measures the round trip: from sending a new set-point
// value to receiving the first telemetry frame that shows it applied. At the end it prints p50/p99/max of that latency
// and the telemetry frames lost (dropped by the server plus gaps in the step sequence).
//
// Profile file (JSON, e.g. scenarios/consoles/slew_and_extend.json):
//   {"description": "...", "instance": "crane", "rate_hz": 50, "interpolation": "linear" | "step",
//    "keyframes": [{"t_s": 0, "values": {"craneSetPoint1[1]": 0.0, "winchSetPoint": 0.0}}, ...]}
// Names without a '.' are prefixed with the instance. Between keyframes values are held ("step") or interpolated
// ("linear"); the profile ends at the last keyframe, after which the console sends zeros once and releases control.
// Unknown keys are errors (a typo must not be silently ignored).
#include <cstdint>
#include <iosfwd>
#include <map>
#include <string>
#include <vector>

namespace marops::app {

struct ConsoleProfile {
  struct Keyframe {
    double t_s = 0.0;
    std::map<std::string, double> values;  // full variable names
  };
  std::string description;
  double rate_hz = 50.0;
  bool linear = true;
  std::vector<std::string> variables;  // every variable any keyframe sets, in first-use order
  std::vector<Keyframe> keyframes;     // sorted by time
  double duration_s() const { return keyframes.empty() ? 0.0 : keyframes.back().t_s; }
  // The value of every variable at time t_s (held before the first keyframe a variable appears in: 0).
  std::vector<double> values_at(double t_s) const;
};

// Throws marops::Error (io/config) naming the file and the JSON path.
ConsoleProfile load_console_profile(const std::string& path, const std::string& default_instance = "crane");

struct ConsoleOptions {
  std::string url = "ws://127.0.0.1:8080/ws";
  std::string profile;            // file; empty with keys = true: keyboard
  bool keys = false;
  std::string instance = "crane";
  double rate_hz = 0.0;           // 0: the profile's (default 50)
  std::string token;
  std::string name = "marops-console";
  double keys_duration_s = 0.0;   // keyboard mode: stop after this time (0: until 'q')
  // Load for benchmarks: extra observer connections, each subscribed to observe_patterns at the full step rate.
  int observers = 0;
  std::vector<std::string> observe_patterns;  // empty: the profile's variables
};

struct ConsoleReport {
  std::int64_t setpoints_sent = 0;      // set-point messages
  std::int64_t latency_samples = 0;
  double latency_p50_s = 0.0, latency_p99_s = 0.0, latency_max_s = 0.0;
  std::int64_t telemetry_frames = 0;
  std::int64_t frames_dropped_by_server = 0;
  std::int64_t step_gaps = 0;           // frames missing from the step sequence
  std::int64_t errors = 0;              // error messages received
  std::string first_error;
  // Observers (options.observers > 0): telemetry frames and values they received, over observe_seconds.
  int observers = 0;
  std::int64_t observer_frames = 0, observer_values = 0, observer_dropped = 0;
  double observe_seconds = 0.0;
  // The server's pacing at the end (its status message).
  double server_lateness_p50_s = 0.0, server_lateness_p99_s = 0.0, server_lateness_max_s = 0.0;
  std::int64_t server_overruns = 0;
  double server_rtf_total = 0.0;
};

// What the keyboard console shows on its live status line (refreshed about 4 times a second).
struct ConsoleStatus {
  std::vector<std::string> setpoint_names;  // short names (without the instance)
  std::vector<double> setpoints;            // in force: as the last telemetry frame shows them (NaN: none yet)
  std::vector<double> joints;               // the crane's state[1..4]: slew angle (rad), strokes cl1..cl3 (m); may be empty
  double round_trip_s = -1.0;               // the last set-point round trip (< 0: none yet)
  std::vector<std::string> alarms;          // active alarms by name
  std::string refused;                      // the server's last refusal of a value (error message), "" for none
};
// One line, no line break: "set-points slew 0.25 boom 0 ... | slew 12.3 deg cl1 1.234 m ... | rt 4.8 ms | alarms
// none | refused: ...". Angles in degrees.
std::string format_status_line(const ConsoleStatus& status);

// Runs the console; throws std::runtime_error when it cannot connect or take control.
ConsoleReport run_console(const ConsoleOptions& options, std::ostream& log);
void print_console_report(const ConsoleReport& report, std::ostream& out);

}  // namespace marops::app
