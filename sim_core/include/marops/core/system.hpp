#pragma once
// A system: named component instances and connections between their variables. build() validates the whole structure
// once (never mid-run): unknown instance or variable names (with the close valid ones listed), type and causality
// mismatches, an input driven twice, and algebraic loops among direct-feedthrough variables (the cycle is printed).
// After build() the system is immutable in structure; Execution steps it.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "marops/core/component.hpp"
#include "marops/core/suggest.hpp"  // closest_names

namespace marops {

// Address of one variable in a system: instance index, type and value reference.
struct VariableHandle {
  std::size_t instance = 0;
  VariableType type = VariableType::real;
  value_ref reference = 0;
  Causality causality = Causality::local;
};

struct Connection {
  std::string from;  // "instance.variable" (an output)
  std::string to;    // "instance.variable" (an input)
  double factor = 1.0;
  double offset = 0.0;  // to = factor * from + offset (real and integer only)
  std::string origin;   // where it was declared, for messages (e.g. "scenario.json: /connections/3")
};

class System {
 public:
  // step_multiple: the component steps every step_multiple base steps (>= 1).
  void add_component(const std::string& name, std::unique_ptr<Component> component, int step_multiple = 1,
                     const std::string& origin = {});
  void connect(const Connection& connection);
  // Connects from[1..n] to to[1..n] for every element that exists in the source (array by name).
  void connect_vector(const std::string& from_array, const std::string& to_array, double factor = 1.0,
                      double offset = 0.0, const std::string& origin = {});

  // Validates; throws Error(config) with every problem found (one per line).
  void build();
  bool built() const { return built_; }

  std::size_t size() const { return instances_.size(); }
  const std::string& name(std::size_t i) const { return instances_[i].name; }
  Component& component(std::size_t i) { return *instances_[i].component; }
  const Component& component(std::size_t i) const { return *instances_[i].component; }
  int step_multiple(std::size_t i) const { return instances_[i].step_multiple; }
  // nullopt-like: throws Error(config) with suggestions when not found.
  std::size_t instance_index(const std::string& name) const;
  bool has_instance(const std::string& name) const;
  VariableHandle resolve(const std::string& full_name) const;  // "instance.variable"
  const VariableDescription& variable(const VariableHandle& h) const;
  // Every variable whose full name matches a glob pattern (* and ?), in declaration order.
  std::vector<std::string> match(const std::string& pattern) const;
  const std::vector<Connection>& connections() const { return connections_; }
  // Resolved connections (valid after build()).
  struct ResolvedConnection {
    VariableHandle from, to;
    double factor, offset;
  };
  const std::vector<ResolvedConnection>& resolved_connections() const { return resolved_; }

 private:
  struct Instance {
    std::string name;
    std::unique_ptr<Component> component;
    int step_multiple;
    std::string origin;
  };
  std::vector<Instance> instances_;
  std::vector<Connection> connections_;
  std::vector<ResolvedConnection> resolved_;
  bool built_ = false;
};

// Glob match with * and ? (no character classes).
bool glob_match(const std::string& pattern, const std::string& text);

}  // namespace marops
