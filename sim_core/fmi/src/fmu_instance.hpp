#pragma once
// An FMU instance and the calls that, in FMI 2 and 3, are alike but for the byte type of the serialized state
// (FMI 2.0 section 2.1.8: char; FMI 3.0 section 2.3.7: fmi3Byte, unsigned char): free the instance; get a state, set
// it, free it, its serialized size, serialize and deserialize (FMI 1.0 has only the first, fmiFreeSlaveInstance).
// The object holds the instance handle (it converts to it), saves and restores the serialized state, and at
// destruction (or free()) frees the state it holds and then the instance. Declare it after the Library that holds
// the functions, so that it is destroyed first.
#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "library.hpp"

namespace marops::fmi {

template <class Byte>
class FmuInstance {
 public:
  using Instance = void*;
  using State = void*;
  // The functions' names in the standard: free instance, then the six state functions (empty for a standard
  // without them: bind_state is then never called).
  struct Names {
    std::string free_instance;
    std::string get;
    std::string set;
    std::string free;
    std::string size;
    std::string serialize;
    std::string deserialize;
  };
  explicit FmuInstance(Names names) : names_(std::move(names)) {}
  ~FmuInstance() { free(); }
  FmuInstance(const FmuInstance&) = delete;
  FmuInstance& operator=(const FmuInstance&) = delete;

  // The instance the FMU's instantiate function returned (taken over: freed at destruction).
  FmuInstance& operator=(Instance handle) {
    handle_ = handle;
    return *this;
  }
  operator Instance() const { return handle_; }
  // Frees the state it holds, then the instance (now rather than at destruction).
  void free() {
    if (!handle_) return;
    if (state_) free_(handle_, &state_);
    free_instance_(handle_);
    handle_ = nullptr;
  }

  void bind(Library& library) { library.bind(free_instance_, names_.free_instance.c_str()); }
  // When the FMU can get, set and serialize its state (the six state functions must then exist).
  void bind_state(Library& library) {
    library.bind(get_, names_.get.c_str());
    library.bind(set_, names_.set.c_str());
    library.bind(free_, names_.free.c_str());
    library.bind(size_, names_.size.c_str());
    library.bind(serialize_, names_.serialize.c_str());
    library.bind(deserialize_, names_.deserialize.c_str());
  }

  // check(status, function name) throws on a status of discard, error or fatal.
  template <class Check>
  std::vector<std::uint8_t> save(Check&& check) {
    const Instance instance = handle_;
    check(get_(instance, &state_), names_.get.c_str());
    std::size_t size = 0;
    check(size_(instance, state_, &size), names_.size.c_str());
    std::vector<std::uint8_t> bytes(size);
    check(serialize_(instance, state_, reinterpret_cast<Byte*>(bytes.data()), size), names_.serialize.c_str());
    return bytes;
  }
  template <class Check>
  void restore(const std::vector<std::uint8_t>& bytes, Check&& check) {
    const Instance instance = handle_;
    State restored = nullptr;
    check(deserialize_(instance, reinterpret_cast<const Byte*>(bytes.data()), bytes.size(), &restored),
          names_.deserialize.c_str());
    const int status = set_(instance, restored);
    free_(instance, &restored);
    check(status, names_.set.c_str());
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
