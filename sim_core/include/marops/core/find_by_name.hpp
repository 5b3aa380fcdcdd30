#pragma once
// The one lookup by name in the core's described lists (a model's variables, a saved state's entries): the first
// element whose `name` equals `name`, or nullptr.
#include <string>

namespace marops {

template <class Element, class List>
const Element* find_by_name(const List& list, const std::string& name) {
  for (const Element& e : list) {
    if (e.name == name) return &e;
  }
  return nullptr;
}

}  // namespace marops
