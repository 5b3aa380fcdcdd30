#pragma once
// The reading of modelDescription.xml that the standards share (description.cpp; FMI 1.0's own elements in
// description_fmi1.cpp): line numbers of elements, errors naming file and line, numbers, value references, ranges,
// start values.
#include <pugixml.hpp>

#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "description.hpp"
#include "marops/core/error.hpp"
#include "marops/core/exact_integer.hpp"

namespace marops::fmi {

// One modelDescription.xml (its text) being read into d.
struct Parser {
  const std::string& xml;
  FmuDescription& d;

  int line_of(const pugi::xml_node& n) const { return line_at(static_cast<std::size_t>(n.offset_debug())); }
  int line_at(std::size_t offset) const {
    int line = 1;
    for (std::size_t i = 0; i < offset && i < xml.size(); ++i) line += xml[i] == '\n' ? 1 : 0;
    return line;
  }
  [[noreturn]] void fail(int line, const std::string& what) const {
    throw_config(d.file + ": modelDescription.xml:" + std::to_string(line) + ": " + what);
  }
  [[noreturn]] void fail(const pugi::xml_node& n, const std::string& what) const { fail(line_of(n), what); }

  double number(const pugi::xml_node& n, const char* attribute) const {
    const std::string text = n.attribute(attribute).value();
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0') fail(n, std::string("attribute ") + attribute + ": expected a number, got '" + text + "'");
    return v;
  }
  std::uint32_t reference(const pugi::xml_node& n) const {
    const std::string text = n.attribute("valueReference").value();
    char* end = nullptr;
    const unsigned long long v = std::strtoull(text.c_str(), &end, 10);
    if (text.empty() || *end != '\0' || text[0] == '-' || v > 0xffffffffull) {
      fail(n, "valueReference: expected an unsigned 32-bit integer, got '" + text + "'");
    }
    return static_cast<std::uint32_t>(v);
  }
  std::vector<std::uint32_t> reference_list(const pugi::xml_node& n, const char* attribute) const {
    std::vector<std::uint32_t> out;
    std::istringstream in(n.attribute(attribute).value());
    std::string word;
    while (in >> word) {
      char* end = nullptr;
      const unsigned long long v = std::strtoull(word.c_str(), &end, 10);
      if (*end != '\0' || word[0] == '-' || v > 0xffffffffull) {
        fail(n, std::string(attribute) + ": expected unsigned integers, got '" + word + "'");
      }
      out.push_back(static_cast<std::uint32_t>(v));
    }
    return out;
  }

  // unit, min, max and items of a type definition or a variable (the variable's own attributes win).
  void ranges(const pugi::xml_node& n, FmiVariable& v) const {
    if (n.attribute("unit")) v.unit = n.attribute("unit").value();
    if (n.attribute("min")) v.min = number(n, "min");
    if (n.attribute("max")) v.max = number(n, "max");
  }
  void items(const pugi::xml_node& type, FmiVariable& v) const {
    for (const auto& item : type.children("Item")) {
      const double value = number(item, "value");
      if (!is_exact_integer(value)) fail(item, "attribute value: an enumeration item's value must be an integer, got '" + std::string(item.attribute("value").value()) + "'");
      v.choices.push_back({static_cast<std::int64_t>(value), item.attribute("name").value()});
    }
  }
  void start_words(const std::string& text, FmiVariable& v) const {
    std::istringstream in(text);
    std::string word;
    while (in >> word) v.start.push_back(word);
  }
};

// FMI 1.0 (description_fmi1.cpp): the model identifier, guid and Co-Simulation implementation of the root element,
// and the variables, checked by FMI 1.0's rules and then written in FMI 2.0's terms (docs/fmi.md gives the mapping).
void read_fmi1_description(const Parser& p, const pugi::xml_node& root);

}  // namespace marops::fmi
