#pragma once
// ssd:ParameterBinding of SSP 1.0: a parameter set (ssv:ParameterSet inline in ssd:ParameterValues, or a .ssv file
// named by source) with an optional parameter mapping (ssm:ParameterMapping inline or a .ssm file) and prefix, read
// into the values it sets (docs/fmi.md, "SSP").
#include <functional>
#include <string>
#include <vector>

#include "ssp_model.hpp"
#include "ssp_units.hpp"
#include "ssp_xml.hpp"

namespace marops::config::ssp {

struct BindingContext {
  std::string folder;   // the .ssd's folder: source files are relative to it
  const Units* units;   // the system structure's ssd:Units
  const Enumerations* enumerations;  // and its ssd:Enumerations
  // A binding of a component names its variables; one of the system names them "component.variable".
  std::string component;  // "" for the system
  // The unit the component declares for a connector ("" when none or no such connector), and whether the component
  // exists (for bindings of the system).
  std::function<std::string(const std::string& component, const std::string& connector)> connector_unit;
  std::function<bool(const std::string& component)> has_component;
  // The enumeration a connector names (its ssc:Enumeration name; "" when none or no such connector).
  std::function<std::string(const std::string& component, const std::string& connector)> connector_enumeration;
};

// Appends the values of one ssd:ParameterBinding to out. Throws Error(config) "<file>:<line>: ..." (the .ssd, .ssv or
// .ssm), Error(io) when a named file cannot be read.
void read_parameter_binding(const XmlFile& ssd, const pugi::xml_node& binding, const BindingContext& context,
                            std::vector<ParameterValue>& out);

}  // namespace marops::config::ssp
