#include "marops/core/declared_state.hpp"

#include <sstream>

#include "marops/core/error.hpp"
#include "marops/core/find_by_name.hpp"

namespace marops {

const EnumNames<StateKind, 4> state_kind_names{{{StateKind::real, "real"},
                                                {StateKind::integer, "integer"},
                                                {StateKind::text, "text"},
                                                {StateKind::opaque, "opaque"}}};

const char* to_string(StateKind k) { return name_of(state_kind_names, k); }

const StateEntry* ComponentState::find(const std::string& name) const {
  return find_by_name<StateEntry>(entries, name);
}

namespace {
std::size_t list_size(const ComponentState& s, StateKind k) {
  switch (k) {
    case StateKind::real: return s.reals.size();
    case StateKind::integer: return s.integers.size();
    case StateKind::text: return s.strings.size();
    case StateKind::opaque: return s.opaque.size();
  }
  return 0;
}

template <class T, class Store, class Load>
DeclaredState::Member array_member(const std::string& name, StateKind kind, T* first, std::size_t count, Store store,
                                   Load load) {
  return {name, kind, [count] { return count; },
          [first, count, store](ComponentState& s) {
            for (std::size_t i = 0; i < count; ++i) store(s, first[i]);
          },
          [first, count, load](const ComponentState& s, std::size_t offset) {
            for (std::size_t i = 0; i < count; ++i) first[i] = load(s, offset + i);
          }};
}
}  // namespace

void DeclaredState::add(Member member) {
  for (const auto& m : members_) {
    if (m.name == member.name) throw_usage(owner_() + ": state '" + member.name + "' declared twice");
  }
  members_.push_back(std::move(member));
}

void DeclaredState::add(const std::string& name, double* first, std::size_t count) {
  add(array_member(
      name, StateKind::real, first, count, [](ComponentState& s, double v) { s.reals.push_back(v); },
      [](const ComponentState& s, std::size_t i) { return s.reals[i]; }));
}

void DeclaredState::add(const std::string& name, std::int64_t* first, std::size_t count) {
  add(array_member(
      name, StateKind::integer, first, count, [](ComponentState& s, std::int64_t v) { s.integers.push_back(v); },
      [](const ComponentState& s, std::size_t i) { return s.integers[i]; }));
}

void DeclaredState::add(const std::string& name, int* first, std::size_t count) {
  add(array_member(
      name, StateKind::integer, first, count,
      [](ComponentState& s, int v) { s.integers.push_back(static_cast<std::int64_t>(v)); },
      [](const ComponentState& s, std::size_t i) { return static_cast<int>(s.integers[i]); }));
}

void DeclaredState::add(const std::string& name, bool* first, std::size_t count) {
  add(array_member(
      name, StateKind::integer, first, count, [](ComponentState& s, bool v) { s.integers.push_back(v ? 1 : 0); },
      [](const ComponentState& s, std::size_t i) { return s.integers[i] != 0; }));
}

void DeclaredState::add(const std::string& name, std::vector<double>* values) {
  add(Member{name, StateKind::real, [values] { return values->size(); },
             [values](ComponentState& s) { s.reals.insert(s.reals.end(), values->begin(), values->end()); },
             [values](const ComponentState& s, std::size_t offset) {
               for (std::size_t i = 0; i < values->size(); ++i) (*values)[i] = s.reals[offset + i];
             }});
}

void DeclaredState::add(const std::string& name, std::mt19937_64* engine) {
  add(Member{name, StateKind::text, [] { return std::size_t{1}; },
             [engine](ComponentState& s) {
               std::ostringstream out;
               out << *engine;
               s.strings.push_back(out.str());
             },
             [this, name, engine](const ComponentState& s, std::size_t offset) {
               std::istringstream in(s.strings[offset]);
               std::mt19937_64 restored;
               in >> restored;
               if (in.fail()) throw_usage(owner_() + ": restore_state: state '" + name + "' is not a random engine's state");
               *engine = restored;
             }});
}

void DeclaredState::add_opaque(const std::string& name, std::function<std::vector<std::uint8_t>()> save,
                               std::function<void(const std::vector<std::uint8_t>&)> restore) {
  add(Member{name, StateKind::opaque, [] { return std::size_t{1}; },
             [save](ComponentState& s) { s.opaque.push_back(save()); },
             [restore](const ComponentState& s, std::size_t offset) { restore(s.opaque[offset]); }});
}

void DeclaredState::save(ComponentState& s) const {
  s.entries.reserve(s.entries.size() + members_.size());
  for (const auto& m : members_) {
    StateEntry e;
    e.name = m.name;
    e.kind = m.kind;
    e.offset = list_size(s, m.kind);
    m.save(s);
    e.count = list_size(s, m.kind) - e.offset;
    s.entries.push_back(std::move(e));
  }
}

void DeclaredState::check(const ComponentState& s) const {
  const std::string who = owner_() + ": restore_state: ";
  if (s.entries.size() != members_.size()) {
    throw_usage(who + "the state has " + std::to_string(s.entries.size()) + " entries, this component declares " +
                std::to_string(members_.size()));
  }
  std::size_t next[4] = {0, 0, 0, 0};  // expected offset per kind: entries are laid out in order
  for (std::size_t i = 0; i < members_.size(); ++i) {
    const Member& m = members_[i];
    const StateEntry& e = s.entries[i];
    if (e.name != m.name) throw_usage(who + "entry " + std::to_string(i) + " is '" + e.name + "', expected '" + m.name + "'");
    if (e.kind != m.kind) {
      throw_usage(who + "state '" + m.name + "' is " + to_string(e.kind) + ", expected " + to_string(m.kind));
    }
    const std::size_t expected = m.size();
    if (e.count != expected) {
      throw_usage(who + "state '" + m.name + "' holds " + std::to_string(e.count) + " values, this component has " +
                  std::to_string(expected));
    }
    std::size_t& offset = next[static_cast<int>(m.kind)];
    if (e.offset != offset || e.offset + e.count > list_size(s, m.kind)) {
      throw_usage(who + "state '" + m.name + "' lies outside its " + to_string(m.kind) + " list");
    }
    offset += e.count;
  }
  for (StateKind k : {StateKind::real, StateKind::integer, StateKind::text, StateKind::opaque}) {
    if (next[static_cast<int>(k)] != list_size(s, k)) {
      throw_usage(who + "the " + to_string(k) + " list holds " + std::to_string(list_size(s, k)) +
                  " values, the entries " + std::to_string(next[static_cast<int>(k)]));
    }
  }
}

void DeclaredState::restore(const ComponentState& s) const {
  check(s);
  for (std::size_t i = 0; i < members_.size(); ++i) members_[i].restore(s, s.entries[i].offset);
}

}  // namespace marops
