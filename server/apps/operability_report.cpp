#include "operability_report.hpp"

#include <filesystem>

#include "html_document.hpp"
#include "marops/core/version.hpp"

namespace marops::app {

namespace fs = std::filesystem;

void write_operability_report(const Operation& op, const std::string& out_dir) {
  const fs::path dir(out_dir);
  const auto csv = [&](const char* name) { return parse_csv(read_text_file((dir / name).string())); };
  HtmlDocument page("marops operability: " + fs::path(op.file).filename().string());
  page.paragraph(std::string("marops ") + version_string + "; operation file " + op.file + "; scenario " + op.scenario);
  page.heading("Limiting Hs against heading");
  page.svg(read_text_file((dir / "operability_polar.svg").string()));
  page.heading("Best heading per Tp (best_heading.csv)");
  page.table(csv("best_heading.csv"));
  page.heading("Limiting Hs per grid point (operability.csv)");
  page.table(csv("operability.csv"));
  page.heading("Every evaluation of the search (operability_evaluations.csv)");
  page.table(csv("operability_evaluations.csv"));
  for (const auto& [what, path] : {std::pair{"Operation file: ", op.file}, std::pair{"Scenario file: ", op.scenario}}) {
    page.heading(what + path);
    try {
      page.preformatted(read_text_file(path));
    } catch (const std::exception& e) {
      page.paragraph(e.what());
    }
  }
  page.save((dir / "report.html").string());
}

}  // namespace marops::app
