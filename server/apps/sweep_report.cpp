#include "sweep_report.hpp"

#include <filesystem>

#include "html_document.hpp"
#include "marops/core/version.hpp"

namespace marops::app {

namespace fs = std::filesystem;

void write_sweep_report(const Sweep& sweep, const std::string& out_dir, const std::string& box_svg,
                        const std::string& report_path) {
  HtmlDocument page("marops sweep: " + fs::path(sweep.file).filename().string());
  page.paragraph(std::string("marops ") + version_string + "; sweep file " + sweep.file + "; scenario " + sweep.scenario);
  page.heading("Box plot");
  if (box_svg.empty()) page.paragraph("No box plot: every case failed.");
  else page.svg(read_text_file(box_svg));
  page.heading("Statistics (sweep.csv)");
  page.table(parse_csv(read_text_file((fs::path(out_dir) / "sweep.csv").string())));
  const fs::path seeds = fs::path(out_dir) / "sweep_seeds.csv";
  if (!sweep.seeds.empty() && fs::exists(seeds)) {
    page.heading("Over the seeds (sweep_seeds.csv)");
    page.table(parse_csv(read_text_file(seeds.string())));
  }
  page.heading("Sweep file: " + sweep.file);
  page.preformatted(sweep.text);
  page.heading("Scenario file: " + sweep.scenario);
  try {
    page.preformatted(read_text_file(sweep.scenario));
  } catch (const std::exception& e) {
    page.paragraph(e.what());  // a merge on another machine may not have the scenario at the same path
  }
  page.save(report_path);
}

}  // namespace marops::app
