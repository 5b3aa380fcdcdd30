#pragma once
// SSP 1.0 enumerations (docs/fmi.md, "SSP"): ssc:Enumeration elements (in the .ssd's ssd:Enumerations or a parameter
// set's ssv:Enumerations) with their ssc:Item name/value pairs, and an ssv:Enumeration value (an item's name)
// resolved to the item's integer value.
#include <cstdint>
#include <string>

#include "ssp_model.hpp"
#include "ssp_xml.hpp"

namespace marops::config::ssp {

// Reads the ssc:Enumeration children of `list` into out (an enumeration already there from an enclosing file is
// replaced: a parameter set's own enumerations win). Throws Error(config) at the line of a missing name or value, an
// item value that is not an integer, a name given twice in one list, an item name or value given twice in one
// enumeration.
void read_enumerations(const XmlFile& file, const pugi::xml_node& list, Enumerations& out);

// The value of the item called `item` of e. Throws Error(config) "<where>: <what>: '<item>' is not an item of
// enumeration '<name>' (declared at ...; its items: a, b, c)".
std::int64_t item_value(const Enumeration& e, const std::string& item, const std::string& where, const std::string& what);

// The names of es, "a, b" ("none" when empty), for messages.
std::string enumeration_names(const Enumerations& es);

}  // namespace marops::config::ssp
