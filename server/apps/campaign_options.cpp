#include "campaign_options.hpp"

#include <algorithm>
#include <thread>

namespace marops::app {

int CampaignOptions::jobs_or_cores() const {
  return jobs > 0 ? jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

CLI::Option* add_campaign_options(CLI::App& cmd, CampaignOptions& o, const std::string& file_name,
                                  const std::string& file_help, const std::string& out_help,
                                  const std::string& jobs_help) {
  CLI::Option* file = cmd.add_option(file_name, o.file, file_help);
  o.out = "out/" + cmd.get_name();
  cmd.add_option("--out", o.out, out_help)->capture_default_str();
  cmd.add_option("--jobs", o.jobs, jobs_help);
  cmd.add_flag("--quiet", o.quiet, "Print nothing but errors");
  return file;
}

}  // namespace marops::app
