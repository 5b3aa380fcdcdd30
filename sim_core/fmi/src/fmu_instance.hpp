#pragma once
// An FMU instance and the calls that, in both standards, are alike but for the byte type of the serialized state
// (FMI 2.0 section 2.1.8: char; FMI 3.0 section 2.3.7: fmi3Byte, unsigned char): free the instance; get a state, set
// it, free it, its serialized size, serialize and deserialize. The object holds the instance handle (it converts to
// it), saves and restores the serialized state, and at destruction frees the state it holds and then the instance.
// Declare it after the Library that holds the functions, so that it is destroyed first.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "library.hpp"

namespace marops::fmi {

template <class Byte>
class FmuInstance {
 public:
  using Instance = void*;
  using State = void*;
  // The functions' names in the standard: free instance, then the six state functions.
  struct Names {
    const char* free_instance;
    const char* get;
    const char* set;
    const char* free;
    const char* size;
    const char* serialize;
    const char* deserialize;
  };
  explicit FmuInstance(const Names& names) : names_(names) {}
  ~FmuInstance() {
    if (!handle_) return;
    if (state_) free_(handle_, &state_);
    free_instance_(handle_);
  }
  FmuInstance(const FmuInstance&) = delete;
  FmuInstance& operator=(const FmuInstance&) = delete;

  // The instance the FMU's instantiate function returned (taken over: freed at destruction).
  FmuInstance& operator=(Instance handle) {
    handle_ = handle;
    return *this;
  }
  operator Instance() const { return handle_; }

  void bind(Library& library) { library.bind(free_instance_, names_.free_instance); }
  // When the FMU can get, set and serialize its state (the six state functions must then exist).
  void bind_state(Library& library) {
    library.bind(get_, names_.get);
    library.bind(set_, names_.set);
    library.bind(free_, names_.free);
    library.bind(size_, names_.size);
    library.bind(serialize_, names_.serialize);
    library.bind(deserialize_, names_.deserialize);
  }

  // check(status, function name) throws on a status of discard, error or fatal.
  template <class Check>
  std::vector<std::uint8_t> save(Check&& check) {
    const Instance instance = handle_;
    check(get_(instance, &state_), names_.get);
    std::size_t size = 0;
    check(size_(instance, state_, &size), names_.size);
    std::vector<std::uint8_t> bytes(size);
    check(serialize_(instance, state_, reinterpret_cast<Byte*>(bytes.data()), size), names_.serialize);
    return bytes;
  }
  template <class Check>
  void restore(const std::vector<std::uint8_t>& bytes, Check&& check) {
    const Instance instance = handle_;
    State restored = nullptr;
    check(deserialize_(instance, reinterpret_cast<const Byte*>(bytes.data()), bytes.size(), &restored),
          names_.deserialize);
    const int status = set_(instance, restored);
    free_(instance, &restored);
    check(status, names_.set);
  }
 private:
  Names names_;
  Instance handle_ = nullptr;
  void (*free_instance_)(Instance) = nullptr;
  int (*get_)(Instance, State*) = nullptr;
  int (*set_)(Instance, State) = nullptr;
  int (*free_)(Instance, State*) = nullptr;
  int (*size_)(Instance, State, std::size_t*) = nullptr;
  int (*serialize_)(Instance, State, Byte[], std::size_t) = nullptr;
  int (*deserialize_)(Instance, const Byte[], std::size_t, State*) = nullptr;
  State state_ = nullptr;
};

}  // namespace marops::fmi
