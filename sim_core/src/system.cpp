#include "marops/core/system.hpp"

#include <algorithm>
#include <functional>
#include <map>
#include <set>
#include <sstream>

#include "marops/core/error.hpp"

namespace marops {

bool glob_match(const std::string& pattern, const std::string& text) {
  // Iterative wildcard match with backtracking on the last '*'.
  std::size_t p = 0, t = 0, star = std::string::npos, mark = 0;
  while (t < text.size()) {
    if (p < pattern.size() && (pattern[p] == '?' || pattern[p] == text[t])) {
      ++p;
      ++t;
    } else if (p < pattern.size() && pattern[p] == '*') {
      star = p++;
      mark = t;
    } else if (star != std::string::npos) {
      p = star + 1;
      t = ++mark;
    } else {
      return false;
    }
  }
  while (p < pattern.size() && pattern[p] == '*') ++p;
  return p == pattern.size();
}

namespace {
std::string join(const std::vector<std::string>& items, const char* sep = ", ") {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) out += (i ? sep : "") + items[i];
  return out;
}

std::string suggestion(const std::string& name, const std::vector<std::string>& candidates) {
  const auto close = closest_names(name, candidates);
  return close.empty() ? std::string() : " (did you mean: " + join(close) + "?)";
}
}  // namespace

void System::add_component(const std::string& name, std::unique_ptr<Component> component, int step_multiple,
                           const std::string& origin) {
  if (built_) throw_usage("System::add_component after build()");
  if (name.empty() || name.find('.') != std::string::npos) {
    throw_config(origin + (origin.empty() ? "" : ": ") + "instance name '" + name +
                 "' must be non-empty and contain no '.'");
  }
  if (has_instance(name)) throw_config(origin + (origin.empty() ? "" : ": ") + "instance '" + name + "' is defined twice");
  if (step_multiple < 1) throw_config(origin + (origin.empty() ? "" : ": ") + "step multiple of '" + name + "' must be >= 1");
  if (!component) throw_usage("System::add_component with a null component");
  instances_.push_back(Instance{name, std::move(component), step_multiple, origin});
}

void System::connect(const Connection& connection) {
  if (built_) throw_usage("System::connect after build()");
  connections_.push_back(connection);
}

void System::connect_vector(const std::string& from_array, const std::string& to_array, double factor, double offset,
                            const std::string& origin) {
  // Expand from[1..n] by what the source declares; the targets are checked at build().
  const auto dot = from_array.find('.');
  if (dot == std::string::npos) throw_config(origin + ": '" + from_array + "' is not instance.variable");
  const std::string instance = from_array.substr(0, dot);
  const std::string base = from_array.substr(dot + 1);
  if (!has_instance(instance)) {
    std::vector<std::string> names;
    for (const auto& i : instances_) names.push_back(i.name);
    throw_config(origin + ": unknown instance '" + instance + "'" + suggestion(instance, names));
  }
  const auto& d = component(instance_index(instance)).description();
  int count = 0;
  for (int k = 1;; ++k) {
    const std::string element = base + "[" + std::to_string(k) + "]";
    if (!d.find(element)) break;
    connections_.push_back(Connection{from_array + "[" + std::to_string(k) + "]", to_array + "[" + std::to_string(k) + "]",
                                      factor, offset, origin});
    ++count;
  }
  if (count == 0) throw_config(origin + ": '" + from_array + "' is not an array (no element '" + base + "[1]')");
}

bool System::has_instance(const std::string& name) const {
  return std::any_of(instances_.begin(), instances_.end(), [&](const Instance& i) { return i.name == name; });
}

std::size_t System::instance_index(const std::string& name) const {
  for (std::size_t i = 0; i < instances_.size(); ++i) {
    if (instances_[i].name == name) return i;
  }
  std::vector<std::string> names;
  for (const auto& i : instances_) names.push_back(i.name);
  throw_config("unknown instance '" + name + "'" + suggestion(name, names));
}

VariableHandle System::resolve(const std::string& full_name) const {
  const auto dot = full_name.find('.');
  if (dot == std::string::npos || dot == 0) {
    throw_config("'" + full_name + "' is not a variable name of the form instance.variable");
  }
  const std::size_t index = instance_index(full_name.substr(0, dot));
  const std::string variable = full_name.substr(dot + 1);
  const auto& d = instances_[index].component->description();
  const VariableDescription* v = d.find(variable);
  if (!v) {
    std::vector<std::string> names;
    for (const auto& var : d.variables) names.push_back(var.name);
    throw_config("unknown variable '" + variable + "' in instance '" + instances_[index].name + "' (" + d.type_name +
                 ")" + suggestion(variable, names));
  }
  return VariableHandle{index, v->type, v->reference, v->causality};
}

const VariableDescription& System::variable(const VariableHandle& h) const {
  for (const auto& v : instances_.at(h.instance).component->description().variables) {
    if (v.type == h.type && v.reference == h.reference) return v;
  }
  throw_usage("System::variable: stale handle");
}

std::vector<std::string> System::match(const std::string& pattern) const {
  std::vector<std::string> out;
  for (const auto& i : instances_) {
    for (const auto& v : i.component->description().variables) {
      std::string full = i.name + "." + v.name;
      if (glob_match(pattern, full)) out.push_back(std::move(full));
    }
  }
  return out;
}

void System::build() {
  if (built_) return;
  std::vector<std::string> problems;
  resolved_.clear();
  std::map<std::pair<std::size_t, std::pair<int, value_ref>>, std::string> driven;  // input -> where

  for (const auto& c : connections_) {
    const std::string where = c.origin.empty() ? std::string() : c.origin + ": ";
    VariableHandle from, to;
    try {
      from = resolve(c.from);
    } catch (const Error& e) {
      problems.push_back(where + "connection from '" + c.from + "': " + e.what());
      continue;
    }
    try {
      to = resolve(c.to);
    } catch (const Error& e) {
      problems.push_back(where + "connection to '" + c.to + "': " + e.what());
      continue;
    }
    if (from.causality != Causality::output) {
      problems.push_back(where + "connection source '" + c.from + "' is " + to_string(from.causality) +
                         ", expected an output");
      continue;
    }
    if (to.causality != Causality::input) {
      problems.push_back(where + "connection target '" + c.to + "' is " + to_string(to.causality) +
                         ", expected an input");
      continue;
    }
    if (from.type != to.type) {
      problems.push_back(where + "type mismatch: '" + c.from + "' is " + to_string(from.type) + " but '" + c.to +
                         "' is " + to_string(to.type));
      continue;
    }
    if (from.type == VariableType::string) {
      problems.push_back(where + "string connections are not supported ('" + c.from + "' -> '" + c.to + "')");
      continue;
    }
    if ((c.factor != 1.0 || c.offset != 0.0) && from.type == VariableType::boolean) {
      problems.push_back(where + "a factor or offset on the boolean connection '" + c.from + "' -> '" + c.to + "'");
      continue;
    }
    const auto key = std::make_pair(to.instance, std::make_pair(static_cast<int>(to.type), to.reference));
    auto [it, inserted] = driven.emplace(key, c.from);
    if (!inserted) {
      problems.push_back(where + "input '" + c.to + "' is driven twice: by '" + it->second + "' and by '" + c.from + "'");
      continue;
    }
    resolved_.push_back(ResolvedConnection{from, to, c.factor, c.offset});
  }

  // Algebraic loops: a graph over variables with edges output -> connected input (connections) and
  // input -> output (direct feedthrough inside a component). A cycle is a loop with no delay.
  if (problems.empty()) {
    using Node = std::string;
    std::map<Node, std::vector<Node>> edges;
    for (const auto& c : connections_) edges[c.from].push_back(c.to);
    for (const auto& i : instances_) {
      for (const auto& v : i.component->description().variables) {
        for (const auto& dep : v.direct_dependencies) edges[i.name + "." + dep].push_back(i.name + "." + v.name);
      }
    }
    std::map<Node, int> color;  // 0 white, 1 on stack, 2 done
    std::vector<Node> stack;
    std::vector<Node> cycle;
    std::function<bool(const Node&)> visit = [&](const Node& n) {
      color[n] = 1;
      stack.push_back(n);
      for (const auto& m : edges[n]) {
        if (color[m] == 1) {
          auto start = std::find(stack.begin(), stack.end(), m);
          cycle.assign(start, stack.end());
          cycle.push_back(m);
          return true;
        }
        if (color[m] == 0 && visit(m)) return true;
      }
      stack.pop_back();
      color[n] = 2;
      return false;
    };
    for (const auto& [n, _] : edges) {
      if (color[n] == 0 && visit(n)) break;
    }
    if (!cycle.empty()) problems.push_back("algebraic loop among direct-feedthrough variables: " + join(cycle, " -> "));
  }

  if (!problems.empty()) {
    std::string message = problems.size() == 1 ? problems.front() : std::to_string(problems.size()) + " problems in the system:\n  " + join(problems, "\n  ");
    throw_config(message);
  }
  built_ = true;
}

}  // namespace marops
