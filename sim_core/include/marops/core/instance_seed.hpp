#pragma once
// The random seed of one component instance: the scenario's seed mixed with the instance's name (FNV-1a of the name,
// then splitmix64), stable across platforms. The scenario loader gives it to every instance, and an exported FMU to
// itself, so an FMU imported under the same instance name draws the same random numbers as the native component.
#include <cstdint>
#include <string>

namespace marops {

inline std::uint64_t instance_seed(std::uint64_t scenario_seed, const std::string& instance_name) {
  std::uint64_t h = 1469598103934665603ull;
  for (const unsigned char c : instance_name) {
    h ^= c;
    h *= 1099511628211ull;
  }
  std::uint64_t z = scenario_seed ^ h;
  z += 0x9e3779b97f4a7c15ull;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

}  // namespace marops
