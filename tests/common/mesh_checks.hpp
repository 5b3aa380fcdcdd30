#pragma once
// Checks of triangle meshes shared by the hull tests (the seakeeping hull mesh and the scenario's scene hull).
#include <array>
#include <map>
#include <utility>
#include <vector>

namespace marops::testing {

// Directed edges whose count differs from that of the reverse edge: zero for a closed, consistently wound surface.
inline int unbalanced_edges(const std::vector<std::array<int, 3>>& triangles) {
  std::map<std::pair<int, int>, int> count;
  for (const auto& t : triangles)
    for (int k = 0; k < 3; ++k) ++count[{t[k], t[(k + 1) % 3]}];
  int bad = 0;
  for (const auto& [edge, n] : count) {
    const auto reverse = count.find({edge.second, edge.first});
    if (reverse == count.end() || reverse->second != n) ++bad;
  }
  return bad;
}

}  // namespace marops::testing
