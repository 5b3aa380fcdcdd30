#include "marops/fmi_export/state_bytes.hpp"

#include <cstring>
#include <string>

#include "marops/core/error.hpp"

namespace marops::fmi_export {

namespace {

struct Writer {
  std::vector<char> out;
  template <class T>
  void raw(const T& v) {
    const char* p = reinterpret_cast<const char*>(&v);
    out.insert(out.end(), p, p + sizeof v);
  }
  void size(std::size_t n) { raw(static_cast<std::uint64_t>(n)); }
  void bytes(const void* p, std::size_t n) {
    size(n);
    out.insert(out.end(), static_cast<const char*>(p), static_cast<const char*>(p) + n);
  }
};

struct Reader {
  const char* p;
  std::size_t left;
  void take(void* to, std::size_t n) {
    if (n > left) throw_usage("fmi2DeSerializeFMUstate: the bytes end inside a state");
    std::memcpy(to, p, n);
    p += n;
    left -= n;
  }
  template <class T>
  T raw() {
    T v{};
    take(&v, sizeof v);
    return v;
  }
  // A length of bytes holding whole values of `unit` bytes, as a count of values.
  std::size_t count_of(std::size_t unit) {
    const std::size_t n = size();
    if (n % unit != 0) throw_usage("fmi2DeSerializeFMUstate: " + std::to_string(n) + " bytes are no whole values");
    return n / unit;
  }
  std::size_t size() {
    const std::uint64_t n = raw<std::uint64_t>();
    if (n > left) throw_usage("fmi2DeSerializeFMUstate: a length of " + std::to_string(n) + " beyond the bytes");
    return static_cast<std::size_t>(n);
  }
  std::string text() {
    std::string s(size(), '\0');
    take(s.data(), s.size());
    return s;
  }
};

}  // namespace

std::vector<char> state_bytes(const ComponentState& s) {
  Writer w;
  w.bytes(s.type_name.data(), s.type_name.size());
  w.size(s.entries.size());
  for (const StateEntry& e : s.entries) {
    w.bytes(e.name.data(), e.name.size());
    w.raw(static_cast<std::int32_t>(e.kind));
    w.size(e.offset);
    w.size(e.count);
  }
  w.bytes(s.reals.data(), s.reals.size() * sizeof(double));
  w.bytes(s.integers.data(), s.integers.size() * sizeof(std::int64_t));
  w.size(s.strings.size());
  for (const std::string& t : s.strings) w.bytes(t.data(), t.size());
  w.size(s.opaque.size());
  for (const auto& blob : s.opaque) w.bytes(blob.data(), blob.size());
  return w.out;
}

ComponentState state_from_bytes(const char* bytes, std::size_t size) {
  Reader r{bytes, size};
  ComponentState s;
  s.type_name = r.text();
  s.entries.resize(r.size());
  for (StateEntry& e : s.entries) {
    e.name = r.text();
    const auto kind = r.raw<std::int32_t>();
    if (kind < 0 || kind > static_cast<std::int32_t>(StateKind::opaque)) {
      throw_usage("fmi2DeSerializeFMUstate: entry '" + e.name + "' has no kind " + std::to_string(kind));
    }
    e.kind = static_cast<StateKind>(kind);
    e.offset = r.raw<std::uint64_t>();
    e.count = r.raw<std::uint64_t>();
  }
  s.reals.resize(r.count_of(sizeof(double)));
  r.take(s.reals.data(), s.reals.size() * sizeof(double));
  s.integers.resize(r.count_of(sizeof(std::int64_t)));
  r.take(s.integers.data(), s.integers.size() * sizeof(std::int64_t));
  s.strings.resize(r.size());
  for (std::string& t : s.strings) t = r.text();
  s.opaque.resize(r.size());
  for (auto& blob : s.opaque) {
    blob.resize(r.size());
    r.take(blob.data(), blob.size());
  }
  if (r.left != 0) throw_usage("fmi2DeSerializeFMUstate: " + std::to_string(r.left) + " bytes after the state");
  return s;
}

}  // namespace marops::fmi_export
