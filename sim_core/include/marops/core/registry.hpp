#pragma once
// Component types by name. The models library registers its types (marops::models::register_all); a scenario's
// "type" field looks them up here. Unknown types list the close valid ones.
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "marops/core/component.hpp"

namespace marops {

class ComponentRegistry {
 public:
  using Factory = std::function<std::unique_ptr<Component>()>;
  void add(const std::string& type_name, Factory factory, const std::string& summary = {});
  // Registers T (default-constructible) under type_name.
  template <typename T>
  void add(const std::string& type_name, const std::string& summary) {
    add(type_name, [] { return std::make_unique<T>(); }, summary);
  }
  bool contains(const std::string& type_name) const;
  // Throws Error(config) "unknown component type 'X' (did you mean: ...)".
  std::unique_ptr<Component> create(const std::string& type_name) const;
  std::vector<std::string> types() const;
  const std::string& summary(const std::string& type_name) const;

 private:
  struct Entry {
    Factory factory;
    std::string summary;
  };
  std::map<std::string, Entry> entries_;
};

}  // namespace marops
