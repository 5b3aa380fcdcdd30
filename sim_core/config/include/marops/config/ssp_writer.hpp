#pragma once
// SSP 1.0 export (docs/fmi.md, "Exporting SSP"): a loaded scenario written as a System Structure Package (.ssp, a zip
// with SystemStructure.ssd at its root and its files under resources/) or as an .ssd with those files in a resources/
// folder beside it, such that reading it back (read_ssp_document, load_ssp_scenario) gives the same system:
//   - one ssd:Component per instance: an FMU (type "fmu") as application/x-fmu-sharedlibrary with its file copied to
//     resources/, a native component as application/x-marops-component with source="marops:TYPE";
//   - a connector for every connected variable and every value set, with its kind, type and (reals) unit; ssd:Units
//     for those units; an ssd:Connection per connection, with ssc:LinearTransformation for a factor or an offset
//     (suppressUnitConversion="true" where the units differ: the factor is the scenario's conversion);
//   - the instance's parameter and start values (parameter sets merged, overrides applied) in resources/NAME.ssv,
//     reals with 17 significant digits; a file a native component's file parameter names copied to resources/;
//   - DefaultExperiment (start and stop time) with marops's annotation org.marops.experiment (base step, seed,
//     tolerance, the recording as marops:Recording), and org.marops.component (stepSize) on an instance with its
//     own step.
// What SSP and these annotations cannot carry is refused (Error(config) naming it): the sections events,
// operator_inputs, environment, alarms and scene (unless left out with `drop`, which may also leave out the
// recording), a component's integrator, isolation and timeout_s.
#include <map>
#include <string>
#include <vector>

#include "marops/config/scenario.hpp"

namespace marops {

struct SspWriteOptions {
  // Top-level sections of the scenario to leave out rather than refuse (e.g. "events"), or "recording".
  std::vector<std::string> drop;
  // Instances written as the FMU file given (an exported native instance, which holds its values itself): a
  // component of type FMU with source resources/<instance>.fmu and no parameter binding.
  std::map<std::string, std::string> fmus;
};

struct SspWriteSummary {
  std::size_t components = 0, connections = 0, values = 0, units = 0;
  std::vector<std::string> files;  // the files written besides SystemStructure.ssd (paths inside the package)
};

// The sections of the scenario SSP cannot carry ("events", ...) that are present and not empty, in file order.
std::vector<std::string> ssp_unsupported_sections(const Scenario& scenario);

// Throws what write_ssp throws for a scenario it cannot write (an extension of out other than .ssp and .ssd, a section
// not dropped, an instance of options.fmus that is not there or has an integrator block), before anything is written.
void check_ssp_exportable(const Scenario& scenario, const std::string& out, const SspWriteOptions& options);

// Writes `out`: an .ssp (replaced if there), or an .ssd (with its files in resources/ beside it). The scenario is
// loaded, not yet initialized. Throws Error(config) for what cannot be written (naming the scenario file, the JSON path
// and what to do), Error(io) for a file that cannot be read or written.
SspWriteSummary write_ssp(const Scenario& scenario, const std::string& out, const SspWriteOptions& options = {});

}  // namespace marops
