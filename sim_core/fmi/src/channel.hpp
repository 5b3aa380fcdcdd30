#pragma once
// The shared-memory channel between marops and an isolated FMU's host process (docs/fmi.md, "Isolation"). One
// memfd, mapped by both: a header with two sequence counters, a request area the parent writes, a reply area the
// child writes and a log area the child appends the FMU's messages to. One call at a time:
//   parent: writes the request (operation, payload), stores request_sequence = n (release), wakes the futex;
//   child:  waits until request_sequence != the last it served, serves, writes the reply, stores reply_sequence = n
//           (release), wakes the futex;
//   parent: waits until reply_sequence == n (acquire), with a timeout, watching the child's life between waits.
// The log area is written by the child only during a call and drained (and emptied) by the parent after it.
// Values are copied as their bytes (doubles stay bit-identical).
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace marops::fmi::channel {

enum class Operation : std::uint32_t {
  open = 1,  // the child has imported the FMU (its first reply, unasked)
  setup, initialize, do_step, terminate,
  get_real, get_integer, get_boolean, get_string,
  set_real, set_integer, set_boolean, set_string,
  save_state, restore_state,
  quit,
};
const char* to_string(Operation op);  // the Component call it serves: "setup", "doStep", ...

enum class Outcome : std::uint32_t { ok = 0, error = 1 };

constexpr std::size_t area_bytes = std::size_t{8} << 20;  // each of request and reply (pages touched only when used)
constexpr std::size_t log_bytes = std::size_t{64} << 10;

struct alignas(64) Header {
  std::atomic<std::uint32_t> request_sequence;
  std::atomic<std::uint32_t> reply_sequence;
  Operation operation;
  std::uint32_t request_size;
  Outcome outcome;
  std::uint32_t error_category;  // marops::ErrorCategory of an error reply
  std::uint32_t lifecycle;       // the component's LifecycleState after the call
  std::uint32_t reply_size;
  std::uint32_t log_size;        // bytes used in the log area
  std::uint32_t log_dropped;     // messages that did not fit
};

constexpr std::size_t request_offset = 4096;
constexpr std::size_t reply_offset = request_offset + area_bytes;
constexpr std::size_t log_offset = reply_offset + area_bytes;
constexpr std::size_t total_bytes = log_offset + log_bytes;

// The mapped channel (memfd, MAP_SHARED) and its areas.
class Region {
 public:
  // Creates the memfd (parent; close-on-exec, handed to the child as a copy) or maps an inherited one (child).
  static Region create();
  static Region attach(int fd);
  Region(Region&& other) noexcept;
  Region& operator=(Region&&) = delete;
  Region(const Region&) = delete;
  ~Region();

  int fd() const { return fd_; }
  Header& header() const { return *static_cast<Header*>(base_); }
  unsigned char* request() const { return static_cast<unsigned char*>(base_) + request_offset; }
  unsigned char* reply() const { return static_cast<unsigned char*>(base_) + reply_offset; }
  unsigned char* log() const { return static_cast<unsigned char*>(base_) + log_offset; }

 private:
  Region(int fd, void* base) : fd_(fd), base_(base) {}
  int fd_ = -1;
  void* base_ = nullptr;
};

// Waits until word != unexpected or timeout_ns (<= 0: no limit) passed; spins briefly, then sleeps in the futex.
// Returns whether the word changed.
bool wait_while_equal(const std::atomic<std::uint32_t>& word, std::uint32_t unexpected, long long timeout_ns);
void wake(std::atomic<std::uint32_t>& word);

// Appends values to an area, bounds-checked: a payload that does not fit throws Error(model) naming the sizes.
class Writer {
 public:
  Writer(unsigned char* area, std::size_t capacity) : area_(area), capacity_(capacity) {}
  void bytes(const void* data, std::size_t n);
  template <class T>
  void value(const T& x) { bytes(&x, sizeof x); }
  void text(const std::string& s);
  void blob(const std::vector<std::uint8_t>& b);
  std::size_t size() const { return size_; }

 private:
  unsigned char* area_;
  std::size_t capacity_;
  std::size_t size_ = 0;
};

// Reads values back in the order written; reading past the end throws Error(model).
class Reader {
 public:
  Reader(const unsigned char* area, std::size_t size) : area_(area), size_(size) {}
  void bytes(void* data, std::size_t n);
  template <class T>
  T value() {
    T x;
    bytes(&x, sizeof x);
    return x;
  }
  std::string text();
  std::vector<std::uint8_t> blob();
  // Points at n elements of T in place (copied by the caller); checks the bounds.
  const unsigned char* take(std::size_t n);
  std::size_t remaining() const { return size_ - at_; }

 private:
  const unsigned char* area_;
  std::size_t size_;
  std::size_t at_ = 0;
};

}  // namespace marops::fmi::channel

namespace marops {
struct ComponentState;
}
namespace marops::fmi::channel {
// A component's saved state as the channel carries it (every list and entry, in order).
void write_state(Writer& out, const ComponentState& state);
ComponentState read_state(Reader& in);
}  // namespace marops::fmi::channel
