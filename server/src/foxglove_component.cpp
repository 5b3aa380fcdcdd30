#include "foxglove_component.hpp"

#include <cmath>
#include <map>
#include <set>
#include <variant>

#include "foxglove_wire.hpp"
#include "marops/core/exact_integer.hpp"

namespace marops::server::foxglove {

using nlohmann::json;

namespace {

// One step of a variable's path: a key, or a bracketed index.
using Segment = std::variant<std::string, long>;

// "a.b[2].c" -> a, b, 2, c. A malformed bracket keeps its text as part of a key.
std::vector<Segment> split_name(const std::string& name) {
  std::vector<Segment> out;
  std::string key;
  for (std::size_t i = 0; i < name.size(); ++i) {
    const char ch = name[i];
    if (ch == '.') {
      if (!key.empty()) out.emplace_back(key);
      key.clear();
    } else if (ch == '[') {
      const auto close = name.find(']', i);
      const std::string digits = close == std::string::npos ? std::string() : name.substr(i + 1, close - i - 1);
      const bool numeric = !digits.empty() && digits.size() < 10 && digits.find_first_not_of("0123456789") == std::string::npos;
      if (!numeric) {
        key += ch;
        continue;
      }
      if (!key.empty()) out.emplace_back(key);
      key.clear();
      out.emplace_back(std::stol(digits));
      i = close;
    } else {
      key += ch;
    }
  }
  if (!key.empty()) out.emplace_back(key);
  return out;
}

std::string prefix_text(const std::vector<Segment>& segments, std::size_t count) {
  std::string out;
  for (std::size_t k = 0; k < count; ++k) {
    if (const auto* s = std::get_if<std::string>(&segments[k])) out += "." + *s;
    else out += "[" + std::to_string(std::get<long>(segments[k])) + "]";
  }
  return out;
}

struct Leaf {
  VariableType type;
  std::string unit, description;
};

std::string leaf_description(const protocol::VariableInfo& v) {
  std::string text = v.name;
  if (!v.unit.empty()) text += " [" + v.unit + "]";
  if (!v.description.empty()) text += ": " + v.description;
  return text;
}

json leaf_schema(const Leaf& leaf) {
  const char* type = leaf.type == VariableType::boolean ? "boolean" : leaf.type == VariableType::integer ? "integer" : "number";
  return json{{"type", type}, {"description", leaf.description}};
}

json schema_of(const json& node, const json::json_pointer& at, const std::map<std::string, Leaf>& leaves) {
  if (node.is_object()) {
    json properties = json::object();
    json required = json::array();
    for (const auto& [key, child] : node.items()) {
      properties[key] = schema_of(child, at / key, leaves);
      required.push_back(key);
    }
    return json{{"type", "object"}, {"properties", std::move(properties)}, {"required", std::move(required)}};
  }
  if (node.is_array()) {
    return json{{"type", "array"},
                {"items", schema_of(node.at(0), at / std::size_t{0}, leaves)},
                {"minItems", node.size()},
                {"maxItems", node.size()}};
  }
  const auto it = leaves.find(at.to_string());
  return it == leaves.end() ? json::object() : leaf_schema(it->second);
}

}  // namespace

ComponentMessage::ComponentMessage(const protocol::Catalogue& catalogue, const std::vector<std::size_t>& indices,
                                   const std::string& instance)
    : skeleton_(json::object()) {
  const auto& variables = catalogue.variables();
  const std::string prefix = instance + ".";
  std::vector<std::vector<Segment>> names;
  // Pass 1: the indices found under each bracketed prefix decide array (no gap) or object.
  std::map<std::string, std::set<long>> bracket_indices;
  for (const auto i : indices) {
    const std::string& full = variables[i].name;
    names.push_back(split_name(full.compare(0, prefix.size(), prefix) == 0 ? full.substr(prefix.size()) : full));
    const auto& segments = names.back();
    for (std::size_t k = 0; k < segments.size(); ++k) {
      if (const auto* index = std::get_if<long>(&segments[k])) bracket_indices[prefix_text(segments, k)].insert(*index);
    }
  }
  std::map<std::string, long> array_base;  // prefix -> lowest index, for the prefixes that become arrays
  for (const auto& [text, set] : bracket_indices) {
    if (*set.rbegin() - *set.begin() + 1 == static_cast<long>(set.size())) array_base[text] = *set.begin();
  }
  // Pass 2: each variable's place; a collision sends it to a top-level key of its full name.
  std::map<std::string, Leaf> leaves;  // pointer text -> leaf
  std::map<std::string, char> interiors{{"", 'o'}};  // pointer text -> 'o' object, 'a' array
  leaves["/timestamp"] = Leaf{VariableType::real, "", "simulation time"};
  skeleton_["timestamp"] = time_json(0);
  for (std::size_t n = 0; n < names.size(); ++n) {
    const auto& info = variables[indices[n]];
    const auto& segments = names[n];
    json::json_pointer ptr;
    std::vector<std::string> tokens;  // ptr's reference tokens
    std::vector<char> kinds;          // the kind of the interior each token is taken in
    bool collides = segments.empty();
    for (std::size_t k = 0; k < segments.size() && !collides; ++k) {
      const bool is_index = std::holds_alternative<long>(segments[k]);
      const char kind = is_index && array_base.count(prefix_text(segments, k)) ? 'a' : 'o';
      const std::string parent = ptr.to_string();
      const auto existing = interiors.find(parent);
      if (leaves.count(parent) || (existing != interiors.end() && existing->second != kind)) collides = true;
      if (!is_index) {
        tokens.push_back(std::get<std::string>(segments[k]));
      } else {
        const long index = std::get<long>(segments[k]);
        tokens.push_back(std::to_string(kind == 'a' ? index - array_base.at(prefix_text(segments, k)) : index));
      }
      kinds.push_back(kind);
      ptr /= tokens.back();
    }
    if (!collides && (leaves.count(ptr.to_string()) || interiors.count(ptr.to_string()))) collides = true;
    if (collides) {
      tokens.assign(1, info.name);
      kinds.assign(1, 'o');
      ptr = json::json_pointer() / info.name;
    }
    // Create the interiors with their kind (an array's later index may come first: it is padded with nulls).
    json* node = &skeleton_;
    json::json_pointer at;
    for (std::size_t k = 0; k < tokens.size(); ++k) {
      interiors.emplace(at.to_string(), kinds[k]);
      if (node->is_null()) *node = kinds[k] == 'a' ? json::array() : json::object();
      if (node->is_array()) {
        const auto position = static_cast<std::size_t>(std::stoul(tokens[k]));
        while (node->size() <= position) node->push_back(nullptr);
        node = &(*node)[position];
      } else {
        node = &(*node)[tokens[k]];
      }
      at /= tokens[k];
    }
    *node = 0;
    leaves[ptr.to_string()] = Leaf{info.type, info.unit, leaf_description(info)};
    indices_.push_back(indices[n]);
    paths_.push_back(ptr);
    types_.push_back(info.type);
  }
  json schema = schema_of(skeleton_, json::json_pointer(), leaves);
  schema["properties"]["timestamp"] = {{"type", "object"},
                                       {"description", "simulation time"},
                                       {"properties", {{"sec", {{"type", "integer"}, {"minimum", 0}}},
                                                       {"nsec", {{"type", "integer"}, {"minimum", 0}, {"maximum", 999999999}}}}},
                                       {"required", {"sec", "nsec"}}};
  schema["title"] = "marops." + instance;
  schema["description"] = "the outputs of the component instance " + instance +
                          " at one step (marops serve, docs/foxglove.md); units in each description, SI";
  schema_ = schema.dump();
}

std::string ComponentMessage::encode(const std::vector<double>& values, std::uint64_t time_ns) const {
  json message = skeleton_;
  message["timestamp"] = time_json(time_ns);
  for (std::size_t k = 0; k < indices_.size(); ++k) {
    const double v = values[indices_[k]];
    json& slot = message[paths_[k]];
    if (types_[k] == VariableType::boolean) slot = v != 0.0;
    else if (types_[k] == VariableType::integer) slot = saturating_int64(v);
    else if (std::isfinite(v)) slot = v;
    else slot = nullptr;
  }
  return message.dump();
}

std::vector<InstanceOutputs> instance_outputs(const protocol::Catalogue& catalogue) {
  std::vector<InstanceOutputs> out;
  std::map<std::string, std::size_t> position;
  const auto& variables = catalogue.variables();
  for (std::size_t i = 0; i < variables.size(); ++i) {
    const auto& v = variables[i];
    if (v.causality != Causality::output || v.type == VariableType::string) continue;
    const auto dot = v.name.find('.');
    if (dot == std::string::npos) continue;
    const std::string instance = v.name.substr(0, dot);
    const auto [it, inserted] = position.emplace(instance, out.size());
    if (inserted) out.push_back(InstanceOutputs{instance, {}});
    out[it->second].indices.push_back(i);
  }
  return out;
}

}  // namespace marops::server::foxglove
