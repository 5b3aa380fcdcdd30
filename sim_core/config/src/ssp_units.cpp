#include "ssp_units.hpp"

#include <cmath>

#include "marops/core/error.hpp"
#include "marops/core/exact_integer.hpp"

namespace marops::config::ssp {

namespace {

constexpr int max_unit_exponent = 64;

constexpr const char* base_names[8] = {"kg", "m", "s", "A", "K", "mol", "cd", "rad"};

std::string dimension_text(const Unit& u) {
  std::string out;
  for (int i = 0; i < 8; ++i) {
    if (u.exponents[static_cast<std::size_t>(i)] == 0) continue;
    out += (out.empty() ? "" : " ") + std::string(base_names[i]);
    if (u.exponents[static_cast<std::size_t>(i)] != 1) out += "^" + std::to_string(u.exponents[static_cast<std::size_t>(i)]);
  }
  return out.empty() ? "dimensionless" : out;
}

}  // namespace

const Unit& find_unit(const std::string& name, const Units& units, const std::string& where) {
  const auto it = units.find(name);
  if (it == units.end()) {
    std::string defined;
    for (const auto& [n, u] : units) defined += (defined.empty() ? "" : ", ") + n;
    throw_config(where + ": unit '" + name + "' is not defined in the <ssd:Units> of the system structure (" +
                 (defined.empty() ? "it defines none" : "defined: " + defined) + ")");
  }
  return it->second;
}

void read_units(const XmlFile& file, const pugi::xml_node& units_element, Units& units) {
  for (const pugi::xml_node u : file.children(units_element, ns_ssc, {"Unit"})) {
    Unit unit;
    unit.name = file.required(u, "name", "the unit's name");
    unit.origin = file.where(u);
    const pugi::xml_node base = file.child(u, ns_ssc, "BaseUnit");
    if (!base) file.fail(u, "unit '" + unit.name + "' has no <ssc:BaseUnit> (its SI exponents, factor and offset)");
    for (int i = 0; i < 8; ++i) {
      if (const auto e = file.optional_number(base, base_names[i])) {
        // SI exponents of real units are small integers; a bound keeps the cast defined for any input.
        if (!is_exact_integer(*e) || std::fabs(*e) > max_unit_exponent) {
          file.fail(base, std::string("exponent '") + base_names[i] + "' must be an integer between -" +
                              std::to_string(max_unit_exponent) + " and " + std::to_string(max_unit_exponent));
        }
        unit.exponents[static_cast<std::size_t>(i)] = static_cast<int>(*e);
      }
    }
    unit.factor = file.optional_number(base, "factor").value_or(1.0);
    unit.offset = file.optional_number(base, "offset").value_or(0.0);
    if (unit.factor == 0.0) file.fail(base, "unit '" + unit.name + "': factor must not be 0");
    if (units.count(unit.name)) file.fail(u, "unit '" + unit.name + "' is defined twice (first at " + units[unit.name].origin + ")");
    units[unit.name] = unit;
  }
}

LinearMap unit_conversion(const std::string& from, const std::string& to, const Units& units, const std::string& where) {
  if (from == to) return {};
  const Unit& a = find_unit(from, units, where);
  const Unit& b = find_unit(to, units, where);
  if (a.exponents != b.exponents) {
    throw_config(where + ": units '" + from + "' (" + dimension_text(a) + ") and '" + to + "' (" + dimension_text(b) +
                 ") have different dimensions: no conversion between them");
  }
  // SI = fa x + oa = fb y + ob  =>  y = (fa / fb) x + (oa - ob) / fb.
  return LinearMap{a.factor / b.factor, (a.offset - b.offset) / b.factor};
}

}  // namespace marops::config::ssp
