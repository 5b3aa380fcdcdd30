#pragma once
// One Foxglove channel per component instance (docs/foxglove.md, "Component channels"): the instance's outputs as one
// JSON message, with a JSON Schema generated from the variable declarations (names, types, units and descriptions).
// A variable's name becomes a path into the message: dots nest objects ("cgShipMotion.ned.north" ->
// {"cgShipMotion": {"ned": {"north": ..}}}); a bracketed index whose siblings run without a gap from their lowest
// index becomes an array position counted from 0 ("tipPosition[1]" -> "tipPosition": [x, ..]), other indices become
// object keys; a name that would collide with another's path keeps its full name as a top-level key. Every message
// starts with "timestamp" (simulation time as {sec, nsec}). A non-finite real is sent as null (the schema allows it).
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "marops/protocol/catalogue.hpp"

namespace marops::server::foxglove {

class ComponentMessage {
 public:
  // The variables of `catalogue` at `indices` (one instance's outputs); `instance` names the schema's title.
  ComponentMessage(const protocol::Catalogue& catalogue, const std::vector<std::size_t>& indices,
                   const std::string& instance);

  const std::string& schema() const { return schema_; }  // JSON Schema (draft 2020-12 keywords only), as text
  // The message of one frame: values are the frame's catalogue values.
  std::string encode(const std::vector<double>& values, std::uint64_t time_ns) const;
  std::size_t size() const { return indices_.size(); }

 private:
  std::vector<std::size_t> indices_;
  std::vector<nlohmann::json::json_pointer> paths_;
  std::vector<VariableType> types_;
  nlohmann::json skeleton_;
  std::string schema_;
};

// The instances of a catalogue with at least one output, in catalogue order of their first variable, each with the
// catalogue indices of its outputs.
struct InstanceOutputs {
  std::string instance;
  std::vector<std::size_t> indices;
};
std::vector<InstanceOutputs> instance_outputs(const protocol::Catalogue& catalogue);

}  // namespace marops::server::foxglove
