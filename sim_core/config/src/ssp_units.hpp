#pragma once
// The units of SSP 1.0 (ssc:Unit with ssc:BaseUnit, in ssd:Units and ssv:Units) and the conversion between two of
// them: the linear map from a value in one unit to the same quantity in the other.
#include "ssp_model.hpp"
#include "ssp_xml.hpp"

namespace marops::config::ssp {

// Reads the ssc:Unit children of a Units element into units (a name defined twice is refused).
void read_units(const XmlFile& file, const pugi::xml_node& units_element, Units& units);

// The unit of that name; Error(config) led by `where` naming the defined ones when there is none.
const Unit& find_unit(const std::string& name, const Units& units, const std::string& where);

struct LinearMap {
  double factor = 1.0;
  double offset = 0.0;
};

// y = factor * x + offset takes a value x in unit `from` to unit `to` (the identity when the names are equal). Throws
// Error(config) led by `where` when a unit is not in units or the two have different dimensions (naming both).
LinearMap unit_conversion(const std::string& from, const std::string& to, const Units& units, const std::string& where);

}  // namespace marops::config::ssp
