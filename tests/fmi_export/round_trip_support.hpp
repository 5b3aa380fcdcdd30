#pragma once
// The scaffolding of the export round trips (fmu_round_trip_test.cpp: one type at a time;
// fmu_scenario_round_trip_test.cpp: the whole DP scenario): export an instance of a loaded scenario as `marops export-fmu --scenario` does, the component
// entry that imports it back, in process or isolated in the host process (docs/fmi.md, "Isolation"), and the
// comparison of every real (bit for bit), integer and boolean variable of the native component with the FMU's.
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "marops/config/scenario.hpp"
#include "marops/fmi/fmu.hpp"
#include "marops/fmi_export/export_fmu.hpp"

namespace marops::round_trip {

// The test binaries are not next to the host executable: name it for every isolated import of this process, unless
// the environment already does.
inline const bool host_named = [] { return ::setenv("MAROPS_FMU_HOST", MAROPS_FMU_HOST_PATH, 0) == 0; }();

// Both ways an FMU is imported: each round trip runs the native scenario and one imported scenario per way side by side.
inline const fmi::Isolation isolations[] = {fmi::Isolation::in_process, fmi::Isolation::process};

// Exports instance `name` of the scenario (loaded from a file in `data_directory`) as `marops export-fmu --scenario
// FILE --instance NAME` does: its values, its step, the scenario's times, tolerance and seed.
inline void export_instance(const Scenario& s, const std::string& name, const std::string& data_directory,
                            const std::string& out) {
  const System& system = s.execution->system();
  const std::size_t index = system.instance_index(name);
  fmi_export::Experiment experiment;
  experiment.start_time_s = to_seconds(s.start_time);
  if (s.duration > 0) experiment.stop_time_s = to_seconds(s.start_time + s.duration);
  experiment.step_size_s = to_seconds(s.base_step * system.step_multiple(index));
  experiment.tolerance = s.tolerance;
  experiment.seed = s.seed;
  fmi_export::export_fmu(system.component(index), experiment, data_directory, MAROPS_FMU_MODULE, out);
}

// The component entry that imports the FMU file as instance `name` (its values are in the FMU).
inline nlohmann::json fmu_entry(const std::string& name, const std::string& fmu, fmi::Isolation isolation) {
  nlohmann::json entry{{"name", name}, {"type", "fmu"}, {"fmu", fmu}};
  if (isolation == fmi::Isolation::process) entry["isolation"] = "process";
  return entry;
}

// A double as text that tells any two apart (17 significant digits).
inline std::string exact(double x) {
  std::ostringstream out;
  out.precision(17);
  out << x;
  return out.str();
}

// The first variable of `native` whose value differs in `fmu` (found by name), as "NAME: X != Y", or "" when every
// real is bit-identical and every integer and boolean equal. Each type is read in one call per component (an isolated
// FMU answers one round trip per call).
inline std::string difference(const Component& native, const Component& fmu) {
  std::vector<value_ref> nr, fr, ni, fi, nb, fb;
  std::vector<std::string> rn, in, bn;
  for (const VariableDescription& v : native.description().variables) {
    const VariableDescription* w = fmu.description().find(v.name);
    if (!w) return v.name + " is not in the FMU";
    if (v.type == VariableType::real) nr.push_back(v.reference), fr.push_back(w->reference), rn.push_back(v.name);
    if (v.type == VariableType::integer) ni.push_back(v.reference), fi.push_back(w->reference), in.push_back(v.name);
    if (v.type == VariableType::boolean) nb.push_back(v.reference), fb.push_back(w->reference), bn.push_back(v.name);
  }
  if (!nr.empty()) {
    std::vector<double> x(nr.size()), y(nr.size());
    native.get_real(nr.data(), nr.size(), x.data());
    fmu.get_real(fr.data(), fr.size(), y.data());
    for (std::size_t i = 0; i < x.size(); ++i) {
      if (std::memcmp(&x[i], &y[i], sizeof(double)) != 0) return rn[i] + ": " + exact(x[i]) + " != " + exact(y[i]);
    }
  }
  if (!ni.empty()) {
    std::vector<std::int64_t> x(ni.size()), y(ni.size());
    native.get_integer(ni.data(), ni.size(), x.data());
    fmu.get_integer(fi.data(), fi.size(), y.data());
    for (std::size_t i = 0; i < x.size(); ++i) {
      if (x[i] != y[i]) return in[i] + ": " + std::to_string(x[i]) + " != " + std::to_string(y[i]);
    }
  }
  if (!nb.empty()) {
    std::unique_ptr<bool[]> x(new bool[nb.size()]), y(new bool[nb.size()]);  // not vector<bool>: a bool per element
    native.get_boolean(nb.data(), nb.size(), x.get());
    fmu.get_boolean(fb.data(), fb.size(), y.get());
    for (std::size_t i = 0; i < nb.size(); ++i) {
      if (x[i] != y[i]) return bn[i] + ": " + std::to_string(x[i]) + " != " + std::to_string(y[i]);
    }
  }
  return {};
}

// The first difference between every instance of `native` and the instance of the same name in `imported`, or "".
inline std::string difference(const System& native, const System& imported) {
  for (std::size_t i = 0; i < native.size(); ++i) {
    const std::string d = difference(native.component(i), imported.component(imported.instance_index(native.name(i))));
    if (!d.empty()) return native.name(i) + "." + d;
  }
  return {};
}

}  // namespace marops::round_trip
