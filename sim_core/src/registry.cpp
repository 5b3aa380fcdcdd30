#include "marops/core/registry.hpp"

#include "marops/core/error.hpp"
#include "marops/core/system.hpp"

namespace marops {

void ComponentRegistry::add(const std::string& type_name, Factory factory, const std::string& summary) {
  if (entries_.count(type_name)) throw_usage("component type '" + type_name + "' registered twice");
  entries_[type_name] = Entry{std::move(factory), summary};
}

bool ComponentRegistry::contains(const std::string& type_name) const { return entries_.count(type_name) != 0; }

std::unique_ptr<Component> ComponentRegistry::create(const std::string& type_name) const {
  auto it = entries_.find(type_name);
  if (it == entries_.end()) {
    const auto close = closest_names(type_name, types());
    std::string hint;
    for (std::size_t i = 0; i < close.size(); ++i) hint += (i ? ", " : "") + close[i];
    throw_config("unknown component type '" + type_name + "'" + (hint.empty() ? "" : " (did you mean: " + hint + "?)"));
  }
  return it->second.factory();
}

std::vector<std::string> ComponentRegistry::types() const {
  std::vector<std::string> out;
  for (const auto& [name, _] : entries_) out.push_back(name);
  return out;
}

const std::string& ComponentRegistry::summary(const std::string& type_name) const {
  auto it = entries_.find(type_name);
  if (it == entries_.end()) throw_usage("unknown component type '" + type_name + "'");
  return it->second.summary;
}

}  // namespace marops
