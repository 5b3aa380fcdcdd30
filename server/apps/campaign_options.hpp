#pragma once
// The options the campaign commands (`marops sweep`, `marops operability`) share: the campaign file, the output
// folder, the runs in parallel and --quiet.
#include <string>

#include <CLI/CLI.hpp>

namespace marops::app {

struct CampaignOptions {
  std::string file;
  std::string out;
  int jobs = 0;     // 0: the number of cores
  bool quiet = false;

  // jobs, or the number of cores (at least 1) when it is 0.
  int jobs_or_cores() const;
};

// Declares FILE (the positional file_name), --out (default out/<the command's name>, shown in the help), --jobs and
// --quiet on cmd with these helps; returns the file's option (for ->required()).
CLI::Option* add_campaign_options(CLI::App& cmd, CampaignOptions& o, const std::string& file_name,
                                  const std::string& file_help, const std::string& out_help,
                                  const std::string& jobs_help);

}  // namespace marops::app
