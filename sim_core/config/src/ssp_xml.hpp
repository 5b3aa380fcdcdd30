#pragma once
// The XML files of SSP 1.0 (.ssd, .ssv, .ssm) as pugixml documents that know their name and the line of each node,
// and the helpers their readers share: elements matched by namespace URI (any prefix bound to it), required and
// numeric attributes, errors "<file>:<line>: <what>".
#include <pugixml.hpp>

#include <optional>
#include <string>
#include <vector>

namespace marops::config::ssp {

// The namespaces of SSP 1.0.
inline constexpr const char* ns_ssd = "http://ssp-standard.org/SSP1/SystemStructureDescription";
inline constexpr const char* ns_ssc = "http://ssp-standard.org/SSP1/SystemStructureCommon";
inline constexpr const char* ns_ssv = "http://ssp-standard.org/SSP1/SystemStructureParameterValues";
inline constexpr const char* ns_ssm = "http://ssp-standard.org/SSP1/SystemStructureParameterMapping";

class XmlFile {
 public:
  // Reads and parses path; `name` is how messages call it (the path, or "x.ssp:SystemStructure.ssd"). Throws
  // Error(io) "<referenced_from>: cannot read '<path>'" when it cannot be read, Error(config) "<name>:<line>: not
  // well-formed XML (<parser message>)".
  XmlFile(const std::string& path, std::string name, const std::string& referenced_from = {});
  XmlFile(const XmlFile&) = delete;
  XmlFile& operator=(const XmlFile&) = delete;

  const pugi::xml_document& document() const { return document_; }
  const std::string& name() const { return name_; }
  const std::string& path() const { return path_; }
  int line(const pugi::xml_node& node) const;          // 1-based line of the node's start tag
  std::string where(const pugi::xml_node& node) const;  // "<name>:<line>"
  [[noreturn]] void fail(const pugi::xml_node& node, const std::string& what) const;  // "<where>: <what>"

  // The namespace URI of the node's (or attribute's) prefix, looked up through the node and its ancestors.
  std::string namespace_of(const pugi::xml_node& node) const;
  // Whether node is element `local` of namespace `uri`.
  bool is(const pugi::xml_node& node, const char* uri, const char* local) const;
  std::string local_name(const pugi::xml_node& node) const;
  // Element children of node (comments, text and processing instructions skipped).
  std::vector<pugi::xml_node> elements(const pugi::xml_node& node) const;
  // The children of node that are `local` in `uri`; fails on any other element child naming the allowed ones.
  std::vector<pugi::xml_node> children(const pugi::xml_node& node, const char* uri,
                                       const std::vector<std::string>& allowed) const;
  // The one child `local` in `uri`, or an empty node; fails when there are two.
  pugi::xml_node child(const pugi::xml_node& node, const char* uri, const char* local) const;

  std::string required(const pugi::xml_node& node, const char* attribute, const std::string& what) const;
  std::optional<std::string> optional(const pugi::xml_node& node, const char* attribute) const;
  // A finite number (xs:double); `what` is named when it is not one.
  double number(const pugi::xml_node& node, const char* attribute, const std::string& what) const;
  std::optional<double> optional_number(const pugi::xml_node& node, const char* attribute) const;

 private:
  std::vector<std::size_t> line_starts_;  // byte offset of each line's first character
  std::string path_;
  std::string name_;
  pugi::xml_document document_;
};

}  // namespace marops::config::ssp
