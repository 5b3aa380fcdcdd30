#include "ssp_enumerations.hpp"

#include <cerrno>
#include <cstdlib>

#include "marops/core/error.hpp"

namespace marops::config::ssp {

void read_enumerations(const XmlFile& file, const pugi::xml_node& list, Enumerations& out) {
  Enumerations read;
  for (const pugi::xml_node n : file.children(list, ns_ssc, {"Enumeration"})) {
    Enumeration e;
    e.name = file.required(n, "name", "the enumeration's name");
    e.origin = file.where(n);
    if (const auto first = read.find(e.name); first != read.end()) {
      file.fail(n, "enumeration '" + e.name + "' is declared twice (first at " + first->second.origin + ")");
    }
    for (const pugi::xml_node item : file.children(n, ns_ssc, {"Item", "Annotations"})) {
      if (file.local_name(item) != "Item") continue;
      const std::string name = file.required(item, "name", "the item's name");
      const std::string text = file.required(item, "value", "the item's integer value");
      char* end = nullptr;
      errno = 0;
      const long long value = std::strtoll(text.c_str(), &end, 10);
      if (text.empty() || *end != '\0' || errno == ERANGE) {
        file.fail(item, "enumeration '" + e.name + "': item '" + name + "': value '" + text + "'; expected an integer");
      }
      for (const auto& [other_name, other_value] : e.items) {
        if (other_name == name) file.fail(item, "enumeration '" + e.name + "': item '" + name + "' is declared twice");
        if (other_value == value) {
          file.fail(item, "enumeration '" + e.name + "': item '" + name + "' has the value " + text + " of item '" +
                              other_name + "'; expected each item's value once");
        }
      }
      e.items.emplace_back(name, static_cast<std::int64_t>(value));
    }
    read[e.name] = e;
  }
  for (auto& [name, e] : read) out[name] = std::move(e);
}

std::int64_t item_value(const Enumeration& e, const std::string& item, const std::string& where, const std::string& what) {
  std::string names;
  for (const auto& [name, value] : e.items) {
    if (name == item) return value;
    names += (names.empty() ? "" : ", ") + name;
  }
  throw_config(where + ": " + what + ": '" + item + "' is not an item of enumeration '" + e.name + "' (declared at " +
               e.origin + "; its items: " + (names.empty() ? std::string("none") : names) + ")");
}

std::string enumeration_names(const Enumerations& es) {
  std::string out;
  for (const auto& [name, e] : es) out += (out.empty() ? "" : ", ") + name;
  return out.empty() ? "none" : out;
}

}  // namespace marops::config::ssp
