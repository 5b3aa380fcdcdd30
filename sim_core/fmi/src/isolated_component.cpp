#include "isolated_component.hpp"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <iostream>
#include <sstream>

#include "core_description.hpp"
#include "marops/core/error.hpp"

namespace marops::fmi {

using channel::Operation;

static_assert(sizeof(bool) == 1, "booleans cross the channel as one byte each");

namespace {

constexpr long long slice_ns = 20'000'000;  // how often a waiting parent looks whether the child is still alive

std::string seconds_text(double t) {
  std::ostringstream out;
  out.precision(12);
  out << t;
  return out.str();
}

}  // namespace

IsolatedComponent::IsolatedComponent(FmuDescription fmu, const std::string& fmu_path,
                                     const std::string& cache_directory, const ImportOptions& options)
    : fmu_(std::move(fmu)), description_(core_description(fmu_)), log_(options.log),
      timeout_ns_(std::llround(options.timeout_s * 1e9)), timeout_s_(options.timeout_s),
      region_(channel::Region::create()) {
  if (!(options.timeout_s > 0.0 && options.timeout_s <= max_timeout_s)) {
    throw_usage(fmu_.file + ": the isolation timeout must be > 0 s and <= " + seconds_text(max_timeout_s) +
                " s, got " + seconds_text(options.timeout_s));
  }
  const std::string executable = find_host_executable(options.host_executable);
  channel::Header& h = region_.header();
  h.operation = Operation::open;
  h.request_size = 0;
  sequence_ = 1;
  h.request_sequence.store(sequence_, std::memory_order_release);
  const int child_fd = region_.fd() == 3 ? 4 : 3;  // dup2 onto another number clears close-on-exec
  process_ = std::make_unique<HostProcess>(
      executable,
      std::vector<std::string>{"--channel", std::to_string(child_fd), "--parent", std::to_string(::getpid()), "--fmu",
                               fmu_path, "--cache", cache_directory},
      region_.fd(), child_fd);
  await(Operation::open);
}

IsolatedComponent::~IsolatedComponent() {
  if (!process_ || process_->ended()) return;
  try {
    call(Operation::quit, 0);
    process_->reap_within(timeout_ns_);
  } catch (const std::exception&) {
    // lost or timed out: the process is already reaped (lost() kills and reaps)
  }
}

std::string IsolatedComponent::who() const {
  return (instance_.empty() ? std::string() : instance_ + " ") + "(FMU " + fmu_.model_name + ", " + fmu_.file + ")";
}

void IsolatedComponent::drain_log() const {
  channel::Header& h = region_.header();
  channel::Reader in(region_.log(), std::min<std::size_t>(h.log_size, channel::log_bytes));
  while (in.remaining() > 0) {
    LogRecord r;
    r.instance = instance_;
    try {
      r.category = in.text();
      r.status = in.text();
      r.message = in.text();
    } catch (const Error&) {
      break;  // the end of the records (or a record cut short by a crash)
    }
    last_message_ = r.message;
    if (log_) log_(r);
    else std::cerr << "fmu " << r.instance << " [" << r.category << "] " << r.status << ": " << r.message << "\n";
  }
  if (h.log_dropped > 0) {
    const LogRecord r{instance_, "marops", "warning",
                      std::to_string(h.log_dropped) + " messages of the FMU did not fit the channel's log area"};
    if (log_) log_(r);
    else std::cerr << "fmu " << r.instance << " [" << r.category << "] " << r.status << ": " << r.message << "\n";
  }
  h.log_size = 0;
  h.log_dropped = 0;
}

void IsolatedComponent::lost(Operation operation, const std::string& what) const {
  state_ = LifecycleState::failed;
  process_->kill_and_reap();
  drain_log();
  throw_model(who() + ": the FMU's host process (isolation \"process\") " + what + " during " +
              channel::to_string(operation) + " at t = " + seconds_text(to_seconds(now_)) + " s" +
              (last_message_.empty() ? "" : " (the FMU's last message: " + last_message_ + ")"));
}

void IsolatedComponent::require_child(Operation operation) const {
  if (process_->known_ended()) {
    throw_model(who() + ": " + channel::to_string(operation) + ": the FMU's host process has ended (it " +
                process_->ending() + "); load the scenario again");
  }
}

channel::Reader IsolatedComponent::call(Operation operation, std::size_t request_size) const {
  require_child(operation);
  channel::Header& h = region_.header();
  h.operation = operation;
  h.request_size = static_cast<std::uint32_t>(request_size);
  h.request_sequence.store(++sequence_, std::memory_order_release);
  channel::wake(h.request_sequence);
  return await(operation);
}

channel::Reader IsolatedComponent::await(Operation operation) const {
  channel::Header& h = region_.header();
  const auto start = std::chrono::steady_clock::now();
  while (!channel::wait_while_equal(h.reply_sequence, sequence_ - 1, slice_ns)) {
    if (process_->ended()) lost(operation, process_->ending());
    const auto waited = std::chrono::steady_clock::now() - start;
    if (std::chrono::duration_cast<std::chrono::nanoseconds>(waited).count() >= timeout_ns_) {
      lost(operation, "did not answer within its timeout of " + seconds_text(timeout_s_) +
                          " s (wall-clock) and was killed");
    }
  }
  drain_log();
  state_ = static_cast<LifecycleState>(h.lifecycle);
  if (h.outcome == channel::Outcome::error) {
    channel::Reader in(region_.reply(), h.reply_size);
    throw Error(static_cast<ErrorCategory>(h.error_category), in.text());
  }
  return channel::Reader(region_.reply(), h.reply_size);
}

void IsolatedComponent::setup(const SetupContext& context) {
  instance_ = context.instance_name;
  now_ = context.start_time;
  channel::Writer out = request();
  out.text(context.instance_name);
  out.value(context.start_time);
  out.value(context.stop_time);
  out.value(context.tolerance);
  out.value(context.seed);
  out.text(context.data_directory);
  call(Operation::setup, out.size());
}

void IsolatedComponent::initialize() { call(Operation::initialize, 0); }

void IsolatedComponent::do_step(time_ns t, time_ns dt) {
  now_ = t;
  channel::Writer out = request();
  out.value(t);
  out.value(dt);
  call(Operation::do_step, out.size());
  now_ = t + dt;
}

void IsolatedComponent::terminate() {
  if (process_->known_ended()) {
    state_ = LifecycleState::terminated;
    return;
  }
  call(Operation::terminate, 0);
}

template <class T>
void IsolatedComponent::get_values(Operation operation, const value_ref* refs, std::size_t n, T* values) const {
  channel::Writer out = request();
  out.value(static_cast<std::uint64_t>(n));
  out.bytes(refs, n * sizeof(value_ref));
  channel::Reader in = call(operation, out.size());
  if constexpr (std::is_same_v<T, std::string>) {
    for (std::size_t i = 0; i < n; ++i) values[i] = in.text();
  } else {
    in.bytes(values, n * sizeof(T));
  }
}

template <class T>
void IsolatedComponent::set_values(Operation operation, const value_ref* refs, std::size_t n, const T* values) {
  channel::Writer out = request();
  out.value(static_cast<std::uint64_t>(n));
  out.bytes(refs, n * sizeof(value_ref));
  if constexpr (std::is_same_v<T, std::string>) {
    for (std::size_t i = 0; i < n; ++i) out.text(values[i]);
  } else {
    out.bytes(values, n * sizeof(T));
  }
  call(operation, out.size());
}

void IsolatedComponent::get_real(const value_ref* refs, std::size_t n, double* values) const {
  get_values(Operation::get_real, refs, n, values);
}
void IsolatedComponent::get_integer(const value_ref* refs, std::size_t n, std::int64_t* values) const {
  get_values(Operation::get_integer, refs, n, values);
}
void IsolatedComponent::get_boolean(const value_ref* refs, std::size_t n, bool* values) const {
  get_values(Operation::get_boolean, refs, n, values);  // bool is one byte on the platforms marops builds for
}
void IsolatedComponent::get_string(const value_ref* refs, std::size_t n, std::string* values) const {
  get_values(Operation::get_string, refs, n, values);
}
void IsolatedComponent::set_real(const value_ref* refs, std::size_t n, const double* values) {
  set_values(Operation::set_real, refs, n, values);
}
void IsolatedComponent::set_integer(const value_ref* refs, std::size_t n, const std::int64_t* values) {
  set_values(Operation::set_integer, refs, n, values);
}
void IsolatedComponent::set_boolean(const value_ref* refs, std::size_t n, const bool* values) {
  set_values(Operation::set_boolean, refs, n, values);
}
void IsolatedComponent::set_string(const value_ref* refs, std::size_t n, const std::string* values) {
  set_values(Operation::set_string, refs, n, values);
}

ComponentState IsolatedComponent::save_state() const {
  channel::Reader in = call(Operation::save_state, 0);
  return channel::read_state(in);
}

void IsolatedComponent::restore_state(const ComponentState& state) {
  channel::Writer out = request();
  channel::write_state(out, state);
  call(Operation::restore_state, out.size());
}

}  // namespace marops::fmi
