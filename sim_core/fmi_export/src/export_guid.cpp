#include "marops/fmi_export/export_guid.hpp"

#include <cstdint>
#include <cstdio>

namespace marops::fmi_export {

namespace {

struct Fnv1a {
  std::uint64_t h;
  void add(const std::string& s) {
    for (const char c : s) step(static_cast<unsigned char>(c));
    step(0);
  }
  void step(unsigned char byte) {
    h ^= byte;
    h *= 0x100000001b3ULL;
  }
};

}  // namespace

std::string export_guid(const std::string& type_name, const std::vector<std::pair<std::string, std::string>>& parameters,
                        const std::string& version) {
  Fnv1a a{0xcbf29ce484222325ULL};
  Fnv1a b{0x84222325cbf29ce4ULL};
  for (Fnv1a* f : {&a, &b}) {
    f->add(type_name);
    for (const auto& [name, value] : parameters) f->add(name + "=" + value);
    f->add(version);
  }
  char text[40];
  std::snprintf(text, sizeof text, "{%08x-%04x-%04x-%04x-%012llx}", static_cast<unsigned>(a.h >> 32),
                static_cast<unsigned>((a.h >> 16) & 0xffffU), static_cast<unsigned>(a.h & 0xffffU),
                static_cast<unsigned>(b.h >> 48), static_cast<unsigned long long>(b.h & 0xffffffffffffULL));
  return text;
}

}  // namespace marops::fmi_export
