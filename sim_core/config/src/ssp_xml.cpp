#include "ssp_xml.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "marops/core/error.hpp"

namespace marops::config::ssp {

namespace {

std::string join(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

std::string prefix_of(const char* qualified) {
  const std::string q = qualified;
  const auto colon = q.find(':');
  return colon == std::string::npos ? std::string() : q.substr(0, colon);
}

}  // namespace

XmlFile::XmlFile(const std::string& path, std::string name, const std::string& referenced_from)
    : path_(path), name_(std::move(name)) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(ErrorCategory::io, (referenced_from.empty() ? path : referenced_from) + ": cannot read '" + path + "'");
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  line_starts_.push_back(0);
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '\n') line_starts_.push_back(i + 1);
  }
  const pugi::xml_parse_result result = document_.load_buffer(text.data(), text.size(), pugi::parse_default, pugi::encoding_utf8);
  if (!result) {
    const auto it = std::upper_bound(line_starts_.begin(), line_starts_.end(), static_cast<std::size_t>(result.offset));
    throw_config(name_ + ":" + std::to_string(it - line_starts_.begin()) + ": not well-formed XML (" +
                 result.description() + ")");
  }
}

int XmlFile::line(const pugi::xml_node& node) const {
  const std::ptrdiff_t offset = node.offset_debug();
  if (offset < 0) return 0;
  const auto it = std::upper_bound(line_starts_.begin(), line_starts_.end(), static_cast<std::size_t>(offset));
  return static_cast<int>(it - line_starts_.begin());
}

std::string XmlFile::where(const pugi::xml_node& node) const { return name_ + ":" + std::to_string(line(node)); }

void XmlFile::fail(const pugi::xml_node& node, const std::string& what) const { throw_config(where(node) + ": " + what); }

std::string XmlFile::namespace_of(const pugi::xml_node& node) const {
  const std::string prefix = prefix_of(node.name());
  const std::string attribute = prefix.empty() ? "xmlns" : "xmlns:" + prefix;
  for (pugi::xml_node n = node; n; n = n.parent()) {
    if (const pugi::xml_attribute a = n.attribute(attribute.c_str())) return a.value();
  }
  return {};
}

std::string XmlFile::local_name(const pugi::xml_node& node) const {
  const std::string q = node.name();
  const auto colon = q.find(':');
  return colon == std::string::npos ? q : q.substr(colon + 1);
}

bool XmlFile::is(const pugi::xml_node& node, const char* uri, const char* local) const {
  return node.type() == pugi::node_element && local_name(node) == local && namespace_of(node) == uri;
}

std::vector<pugi::xml_node> XmlFile::elements(const pugi::xml_node& node) const {
  std::vector<pugi::xml_node> out;
  for (const pugi::xml_node c : node.children()) {
    if (c.type() == pugi::node_element) out.push_back(c);
  }
  return out;
}

std::vector<pugi::xml_node> XmlFile::children(const pugi::xml_node& node, const char* uri,
                                              const std::vector<std::string>& allowed) const {
  std::vector<pugi::xml_node> out;
  for (const pugi::xml_node c : elements(node)) {
    const std::string local = local_name(c);
    if (namespace_of(c) == uri && std::find(allowed.begin(), allowed.end(), local) != allowed.end()) {
      out.push_back(c);
      continue;
    }
    // Annotations are for tools; marops reads its own where it documents one and skips the others.
    if (local == "Annotations") continue;
    fail(c, "unexpected element <" + std::string(c.name()) + "> (namespace '" + namespace_of(c) + "') in <" +
                node.name() + ">; expected " + join(allowed) + " of " + uri);
  }
  return out;
}

pugi::xml_node XmlFile::child(const pugi::xml_node& node, const char* uri, const char* local) const {
  pugi::xml_node found;
  for (const pugi::xml_node c : elements(node)) {
    if (!is(c, uri, local)) continue;
    if (found) fail(c, std::string("a second <") + c.name() + "> in <" + node.name() + ">; expected at most one");
    found = c;
  }
  return found;
}

std::string XmlFile::required(const pugi::xml_node& node, const char* attribute, const std::string& what) const {
  const pugi::xml_attribute a = node.attribute(attribute);
  if (!a) fail(node, std::string("<") + node.name() + "> has no attribute '" + attribute + "' (" + what + ")");
  return a.value();
}

std::optional<std::string> XmlFile::optional(const pugi::xml_node& node, const char* attribute) const {
  const pugi::xml_attribute a = node.attribute(attribute);
  if (!a) return std::nullopt;
  return std::string(a.value());
}

double XmlFile::number(const pugi::xml_node& node, const char* attribute, const std::string& what) const {
  const std::string text = required(node, attribute, what);
  char* end = nullptr;
  const double x = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(x)) {
    fail(node, std::string("attribute '") + attribute + "': expected " + what + ", got '" + text + "'");
  }
  return x;
}

std::optional<double> XmlFile::optional_number(const pugi::xml_node& node, const char* attribute) const {
  if (!node.attribute(attribute)) return std::nullopt;
  return number(node, attribute, "a number");
}

}  // namespace marops::config::ssp
