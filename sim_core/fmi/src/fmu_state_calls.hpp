#pragma once
// The FMU-state calls, alike in both standards but for the byte type of the serialized state (FMI 2.0 section 2.1.8:
// char; FMI 3.0 section 2.3.7: fmi3Byte, unsigned char): get a state, set it, free it, its serialized size, serialize
// and deserialize. One object binds the six functions, saves and restores the serialized state and frees the state it
// holds.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "library.hpp"

namespace marops::fmi {

template <class Byte>
class FmuStateCalls {
 public:
  using Instance = void*;
  using State = void*;
  // The six functions' names in the standard, in the order get, set, free, size, serialize, deserialize.
  struct Names {
    const char* get;
    const char* set;
    const char* free;
    const char* size;
    const char* serialize;
    const char* deserialize;
  };
  explicit FmuStateCalls(const Names& names) : names_(names) {}

  void bind(Library& library) {
    library.bind(get_, names_.get);
    library.bind(set_, names_.set);
    library.bind(free_, names_.free);
    library.bind(size_, names_.size);
    library.bind(serialize_, names_.serialize);
    library.bind(deserialize_, names_.deserialize);
  }

  // check(status, function name) throws on a status of discard, error or fatal.
  template <class Check>
  std::vector<std::uint8_t> save(Instance instance, Check&& check) {
    check(get_(instance, &state_), names_.get);
    std::size_t size = 0;
    check(size_(instance, state_, &size), names_.size);
    std::vector<std::uint8_t> bytes(size);
    check(serialize_(instance, state_, reinterpret_cast<Byte*>(bytes.data()), size), names_.serialize);
    return bytes;
  }
  template <class Check>
  void restore(Instance instance, const std::vector<std::uint8_t>& bytes, Check&& check) {
    State restored = nullptr;
    check(deserialize_(instance, reinterpret_cast<const Byte*>(bytes.data()), bytes.size(), &restored),
          names_.deserialize);
    const int status = set_(instance, restored);
    free_(instance, &restored);
    check(status, names_.set);
  }
  // Frees the state a save left with the FMU (before the instance is freed).
  void release(Instance instance) {
    if (state_) free_(instance, &state_);
    state_ = nullptr;
  }

 private:
  Names names_;
  int (*get_)(Instance, State*) = nullptr;
  int (*set_)(Instance, State) = nullptr;
  int (*free_)(Instance, State*) = nullptr;
  int (*size_)(Instance, State, std::size_t*) = nullptr;
  int (*serialize_)(Instance, State, Byte[], std::size_t) = nullptr;
  int (*deserialize_)(Instance, const Byte[], std::size_t, State*) = nullptr;
  State state_ = nullptr;
};

}  // namespace marops::fmi
