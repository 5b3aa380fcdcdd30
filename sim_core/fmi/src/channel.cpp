#include "channel.hpp"

#include <linux/futex.h>
#include <sys/mman.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <ctime>

#include "marops/core/component.hpp"
#include "marops/core/error.hpp"

namespace marops::fmi::channel {

const char* to_string(Operation op) {
  switch (op) {
    case Operation::open: return "loading the FMU";
    case Operation::setup: return "setup (instantiate, enter initialization mode)";
    case Operation::initialize: return "initialize (exit initialization mode)";
    case Operation::do_step: return "doStep";
    case Operation::terminate: return "terminate";
    case Operation::get_real: case Operation::get_integer: case Operation::get_boolean: case Operation::get_string:
      return "a get of values";
    case Operation::set_real: case Operation::set_integer: case Operation::set_boolean: case Operation::set_string:
      return "a set of values";
    case Operation::save_state: return "saving the FMU state";
    case Operation::restore_state: return "restoring the FMU state";
    case Operation::quit: return "quitting";
  }
  return "a call";
}

Region Region::create() {
  // Close-on-exec: the child gets its own copy (HostProcess), other children none.
  const int fd = static_cast<int>(::syscall(SYS_memfd_create, "marops-fmu-channel", MFD_CLOEXEC));
  if (fd < 0) throw_model(std::string("FMU isolation: memfd_create failed: ") + std::strerror(errno));
  if (::ftruncate(fd, static_cast<off_t>(total_bytes)) != 0) {
    const int e = errno;
    ::close(fd);
    throw_model(std::string("FMU isolation: cannot size the shared memory: ") + std::strerror(e));
  }
  return attach(fd);
}

Region Region::attach(int fd) {
  void* base = ::mmap(nullptr, total_bytes, PROT_READ | PROT_WRITE, MAP_SHARED, fd, 0);
  if (base == MAP_FAILED) {
    const int e = errno;
    ::close(fd);
    throw_model(std::string("FMU isolation: cannot map the shared memory: ") + std::strerror(e));
  }
  return Region(fd, base);
}

Region::Region(Region&& other) noexcept : fd_(other.fd_), base_(other.base_) {
  other.fd_ = -1;
  other.base_ = nullptr;
}

Region::~Region() {
  if (base_) ::munmap(base_, total_bytes);
  if (fd_ >= 0) ::close(fd_);
}

namespace {

long futex(const std::atomic<std::uint32_t>& word, int op, std::uint32_t value, const timespec* timeout) {
  // A shared (not private) futex: the word lives in memory mapped by two processes.
  return ::syscall(SYS_futex, reinterpret_cast<const std::uint32_t*>(&word), op, value, timeout, nullptr, 0);
}

}  // namespace

bool wait_while_equal(const std::atomic<std::uint32_t>& word, std::uint32_t unexpected, long long timeout_ns) {
  for (int spin = 0; spin < 256; ++spin) {  // a few microseconds: a reply on another core comes that fast
    if (word.load(std::memory_order_acquire) != unexpected) return true;
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();
#endif
  }
  const auto start = std::chrono::steady_clock::now();
  while (word.load(std::memory_order_acquire) == unexpected) {
    timespec slice{};
    if (timeout_ns > 0) {
      const long long left =
          timeout_ns - std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - start).count();
      if (left <= 0) return false;
      slice.tv_sec = static_cast<time_t>(left / 1000000000);
      slice.tv_nsec = static_cast<long>(left % 1000000000);
    } else {
      slice.tv_sec = 1;
    }
    futex(word, FUTEX_WAIT, unexpected, &slice);  // EAGAIN (changed), EINTR, ETIMEDOUT: look again
  }
  return true;
}

void wake(std::atomic<std::uint32_t>& word) { futex(word, FUTEX_WAKE, 1, nullptr); }

void Writer::bytes(const void* data, std::size_t n) {
  if (n > capacity_ - size_) {
    throw_model("FMU isolation: a message of more than " + std::to_string(capacity_) +
                " bytes does not fit the shared-memory channel");
  }
  if (n > 0) std::memcpy(area_ + size_, data, n);
  size_ += n;
}

void Writer::text(const std::string& s) {
  value(static_cast<std::uint64_t>(s.size()));
  bytes(s.data(), s.size());
}

void Writer::blob(const std::vector<std::uint8_t>& b) {
  value(static_cast<std::uint64_t>(b.size()));
  bytes(b.data(), b.size());
}

const unsigned char* Reader::take(std::size_t n) {
  if (n > size_ - at_) throw_model("FMU isolation: a message from the other side is truncated");
  const unsigned char* p = area_ + at_;
  at_ += n;
  return p;
}

void Reader::bytes(void* data, std::size_t n) {
  const unsigned char* p = take(n);
  if (n > 0) std::memcpy(data, p, n);
}

std::string Reader::text() {
  const auto n = static_cast<std::size_t>(value<std::uint64_t>());
  const unsigned char* p = take(n);
  return std::string(reinterpret_cast<const char*>(p), n);
}

std::vector<std::uint8_t> Reader::blob() {
  const auto n = static_cast<std::size_t>(value<std::uint64_t>());
  const unsigned char* p = take(n);
  return std::vector<std::uint8_t>(p, p + n);
}

void write_state(Writer& out, const ComponentState& state) {
  out.text(state.type_name);
  out.value(static_cast<std::uint64_t>(state.entries.size()));
  for (const StateEntry& e : state.entries) {
    out.text(e.name);
    out.value(static_cast<std::uint32_t>(e.kind));
    out.value(static_cast<std::uint64_t>(e.offset));
    out.value(static_cast<std::uint64_t>(e.count));
  }
  out.value(static_cast<std::uint64_t>(state.reals.size()));
  out.bytes(state.reals.data(), state.reals.size() * sizeof(double));
  out.value(static_cast<std::uint64_t>(state.integers.size()));
  out.bytes(state.integers.data(), state.integers.size() * sizeof(std::int64_t));
  out.value(static_cast<std::uint64_t>(state.strings.size()));
  for (const std::string& s : state.strings) out.text(s);
  out.value(static_cast<std::uint64_t>(state.opaque.size()));
  for (const auto& b : state.opaque) out.blob(b);
}

ComponentState read_state(Reader& in) {
  ComponentState state;
  state.type_name = in.text();
  state.entries.resize(static_cast<std::size_t>(in.value<std::uint64_t>()));
  for (StateEntry& e : state.entries) {
    e.name = in.text();
    e.kind = static_cast<StateKind>(in.value<std::uint32_t>());
    e.offset = static_cast<std::size_t>(in.value<std::uint64_t>());
    e.count = static_cast<std::size_t>(in.value<std::uint64_t>());
  }
  state.reals.resize(static_cast<std::size_t>(in.value<std::uint64_t>()));
  in.bytes(state.reals.data(), state.reals.size() * sizeof(double));
  state.integers.resize(static_cast<std::size_t>(in.value<std::uint64_t>()));
  in.bytes(state.integers.data(), state.integers.size() * sizeof(std::int64_t));
  state.strings.resize(static_cast<std::size_t>(in.value<std::uint64_t>()));
  for (std::string& s : state.strings) s = in.text();
  state.opaque.resize(static_cast<std::size_t>(in.value<std::uint64_t>()));
  for (auto& b : state.opaque) b = in.blob();
  return state;
}

}  // namespace marops::fmi::channel
