#pragma once
// `marops replay RUN_DIR`: re-runs a recorded server session unpaced. It loads RUN_DIR/scenario.json (the resolved
// scenario), applies every command of RUN_DIR/commands.jsonl before the step it was applied at, runs the number of
// steps in RUN_DIR/run.json and writes the recorder's CSV (default RUN_DIR/replay.csv). The results are
// byte-identical to RUN_DIR/results.csv: same scenario, same commands at the same steps, deterministic models.
#include <cstdint>
#include <optional>
#include <string>

namespace marops::app {

struct ReplayOptions {
  std::string run_dir;
  std::string output;                  // default RUN_DIR/replay.csv
  std::optional<std::int64_t> steps;   // default: run.json "steps"
  bool compare = true;                 // compare with RUN_DIR/results.csv
};

struct ReplayResult {
  std::int64_t steps = 0;
  std::size_t commands = 0;
  bool failed = false;           // the model failed during the replay (as it did in the session, when run.json says so)
  std::optional<bool> identical; // set when compared
  std::string output;
  std::string difference;        // first differing line when not identical
};

// Throws marops::Error (io/config) for an unreadable or invalid run folder.
ReplayResult replay_run(const ReplayOptions& options);

}  // namespace marops::app
