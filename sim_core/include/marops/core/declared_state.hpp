#pragma once
// The declared state of a component: the members that save_state / restore_state carry, each declared once by name
// and bound to the memory that holds it (as a variable is bound to its member). NativeComponent owns one and declares
// its variables and lifecycle in it; a model adds the internal state that is not a variable (filters, discrete
// integrators, flags, counters, random engines) through NativeComponent::state(); an imported model adds its
// serialized state as an opaque blob.
//
// save() appends one StateEntry per member, in declaration order, and the member's values to the list of its kind.
// restore() first checks the whole saved state against the declarations (type, entry names, kinds, sizes) and throws
// Error(usage) naming the first difference; only then it writes the members, in declaration order.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <random>
#include <string>
#include <type_traits>
#include <vector>

#include "marops/core/component.hpp"

namespace marops {

class DeclaredState {
 public:
  // A member in its most general form. size() is the number of values it holds now (for a vector: its current size;
  // for an opaque member: 1 blob); save appends size() values to the list of its kind; restore reads size() values
  // from that list starting at offset (the sizes were checked before).
  struct Member {
    std::string name;
    StateKind kind = StateKind::real;
    std::function<std::size_t()> size;
    std::function<void(ComponentState&)> save;
    std::function<void(const ComponentState&, std::size_t offset)> restore;
  };

  // `owner` names the component in errors ("<instance> (<type>)"); it is asked when an error is raised.
  explicit DeclaredState(std::function<std::string()> owner) : owner_(std::move(owner)) {}

  // Throws Error(usage) when the name is declared twice.
  void add(Member member);
  // Fixed-size arrays of count values at first (count 1: a scalar).
  void add(const std::string& name, double* first, std::size_t count);
  void add(const std::string& name, std::int64_t* first, std::size_t count);
  void add(const std::string& name, int* first, std::size_t count);
  void add(const std::string& name, bool* first, std::size_t count);
  template <class E, std::enable_if_t<std::is_enum_v<E>, int> = 0>
  void add(const std::string& name, E* first, std::size_t count) {
    add(Member{name, StateKind::integer, [count] { return count; },
               [first, count](ComponentState& s) {
                 for (std::size_t i = 0; i < count; ++i) s.integers.push_back(static_cast<std::int64_t>(first[i]));
               },
               [first, count](const ComponentState& s, std::size_t offset) {
                 for (std::size_t i = 0; i < count; ++i) first[i] = static_cast<E>(s.integers[offset + i]);
               }});
  }
  // A vector whose size is set at initialize and fixed from then on: a restore needs the same size.
  void add(const std::string& name, std::vector<double>* values);
  // A random engine, saved in its standard text form (exact).
  void add(const std::string& name, std::mt19937_64* engine);
  // Opaque state: a blob produced by save and given back to restore (e.g. an FMU's serialized state).
  void add_opaque(const std::string& name, std::function<std::vector<std::uint8_t>()> save,
                  std::function<void(const std::vector<std::uint8_t>&)> restore);

  void save(ComponentState& s) const;
  // Throws Error(usage) "<owner>: restore_state: <what differs>" and changes nothing when the state does not match.
  void check(const ComponentState& s) const;
  void restore(const ComponentState& s) const;

  std::size_t size() const { return members_.size(); }

 private:
  std::function<std::string()> owner_;
  std::vector<Member> members_;
};

}  // namespace marops
