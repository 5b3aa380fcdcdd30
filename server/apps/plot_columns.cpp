#include "plot_columns.hpp"

#include "marops/core/math/constants.hpp"

namespace marops::app {

ColumnSelection select_columns(const std::vector<std::string>& names, const std::vector<std::string>& patterns,
                               const ColumnInfos& infos, int max_panels) {
  const std::vector<std::string> wanted = patterns.empty() ? std::vector<std::string>{"*"} : patterns;
  ColumnSelection s;
  for (std::size_t c = 0; c < names.size(); ++c) {
    bool exact = false, glob = false;
    for (const auto& p : wanted) {
      if (p == names[c]) exact = true;
      else if (p.find_first_of("*?") != std::string::npos && glob_match(p, names[c])) glob = true;
    }
    if (!exact && !glob) continue;
    if (!exact) {
      const auto info = infos.find(names[c]);
      if (info != infos.end() && info->second.causality != Causality::output) {
        ++s.not_outputs_skipped;
        continue;
      }
    }
    ++s.matched;
    if (static_cast<int>(s.columns.size()) < max_panels) s.columns.push_back(c);
  }
  return s;
}

std::pair<std::string, double> display_unit(const std::string& unit, bool degrees) {
  if (degrees && unit.compare(0, 3, "rad") == 0) return {"deg" + unit.substr(3), math::rad_to_deg(1.0)};
  return {unit, 1.0};
}

std::string panel_title(const std::string& name, const std::string& unit) {
  return unit.empty() || unit == "1" ? name : name + " [" + unit + "]";
}

}  // namespace marops::app
