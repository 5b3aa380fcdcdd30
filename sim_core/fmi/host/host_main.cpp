// marops-fmu-host: runs one FMU for a marops process that imported it with "isolation": "process" (docs/fmi.md).
//   marops-fmu-host --channel FD --parent PID --fmu FILE --cache DIR
// FD is the shared-memory channel (a memfd inherited from the parent); the host imports the FMU in its own process
// and serves the parent's calls until told to quit. It dies with its parent (PR_SET_PDEATHSIG). Not for direct use.
#include <sys/prctl.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <string>

#include "channel.hpp"
#include "marops/core/component.hpp"
#include "marops/core/error.hpp"
#include "marops/fmi/fmu.hpp"

// Under AddressSanitizer the host leaves crash signals to the kernel, so that the parent sees an FMU's segfault as
// the signal it is (ASan would otherwise report it and exit with code 1). Memory errors ASan detects are still
// reported. Never called in a build without ASan.
extern "C" const char* __asan_default_options() {
  return "handle_segv=0:handle_sigbus=0:handle_sigfpe=0:handle_sigill=0:handle_abort=0";
}

namespace {

using namespace marops;
namespace channel = marops::fmi::channel;
using channel::Operation;

struct Arguments {
  int channel_fd = -1;
  pid_t parent = 0;
  std::string fmu;
  std::string cache;
};

Arguments parse(int argc, char** argv) {
  Arguments a;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string key = argv[i];
    const char* value = argv[i + 1];
    if (key == "--channel") a.channel_fd = std::atoi(value);
    else if (key == "--parent") a.parent = static_cast<pid_t>(std::atol(value));
    else if (key == "--fmu") a.fmu = value;
    else if (key == "--cache") a.cache = value;
  }
  return a;
}

// Appends the FMU's messages to the channel's log area (the parent drains it after each call).
void append_log(const channel::Region& region, const fmi::LogRecord& r) {
  channel::Header& h = region.header();
  const std::size_t need = 3 * sizeof(std::uint64_t) + r.category.size() + r.status.size() + r.message.size();
  if (need > channel::log_bytes - h.log_size) {
    ++h.log_dropped;
    return;
  }
  channel::Writer out(region.log() + h.log_size, channel::log_bytes - h.log_size);
  out.text(r.category);
  out.text(r.status);
  out.text(r.message);
  h.log_size += static_cast<std::uint32_t>(out.size());
}

template <class T>
void get(const Component& c, channel::Reader& in, channel::Writer& out,
         void (Component::*getter)(const value_ref*, std::size_t, T*) const) {
  const auto n = static_cast<std::size_t>(in.value<std::uint64_t>());
  std::vector<value_ref> refs(n);
  in.bytes(refs.data(), n * sizeof(value_ref));
  if constexpr (std::is_same_v<T, bool>) {
    std::unique_ptr<bool[]> values(new bool[n]);
    (c.*getter)(refs.data(), n, values.get());
    out.bytes(values.get(), n);
  } else {
    std::vector<T> values(n);
    (c.*getter)(refs.data(), n, values.data());
    if constexpr (std::is_same_v<T, std::string>) {
      for (const std::string& s : values) out.text(s);
    } else {
      out.bytes(values.data(), n * sizeof(T));
    }
  }
}

template <class T>
void set(Component& c, channel::Reader& in, void (Component::*setter)(const value_ref*, std::size_t, const T*)) {
  const auto n = static_cast<std::size_t>(in.value<std::uint64_t>());
  std::vector<value_ref> refs(n);
  in.bytes(refs.data(), n * sizeof(value_ref));
  if constexpr (std::is_same_v<T, bool>) {
    std::unique_ptr<bool[]> values(new bool[n]);
    in.bytes(values.get(), n);
    (c.*setter)(refs.data(), n, values.get());
  } else if constexpr (std::is_same_v<T, std::string>) {
    std::vector<std::string> values(n);
    for (std::string& s : values) s = in.text();
    (c.*setter)(refs.data(), n, values.data());
  } else {
    std::vector<T> values(n);
    in.bytes(values.data(), n * sizeof(T));
    (c.*setter)(refs.data(), n, values.data());
  }
}

void serve(Component& c, Operation op, channel::Reader& in, channel::Writer& out) {
  switch (op) {
    case Operation::setup: {
      SetupContext context;
      context.instance_name = in.text();
      context.start_time = in.value<time_ns>();
      context.stop_time = in.value<time_ns>();
      context.tolerance = in.value<double>();
      context.seed = in.value<std::uint64_t>();
      context.data_directory = in.text();
      c.setup(context);
      break;
    }
    case Operation::initialize: c.initialize(); break;
    case Operation::do_step: {
      const auto t = in.value<time_ns>();
      const auto dt = in.value<time_ns>();
      c.do_step(t, dt);
      break;
    }
    case Operation::terminate: c.terminate(); break;
    case Operation::get_real: get<double>(c, in, out, &Component::get_real); break;
    case Operation::get_integer: get<std::int64_t>(c, in, out, &Component::get_integer); break;
    case Operation::get_boolean: get<bool>(c, in, out, &Component::get_boolean); break;
    case Operation::get_string: get<std::string>(c, in, out, &Component::get_string); break;
    case Operation::set_real: set<double>(c, in, &Component::set_real); break;
    case Operation::set_integer: set<std::int64_t>(c, in, &Component::set_integer); break;
    case Operation::set_boolean: set<bool>(c, in, &Component::set_boolean); break;
    case Operation::set_string: set<std::string>(c, in, &Component::set_string); break;
    case Operation::save_state: channel::write_state(out, c.save_state()); break;
    case Operation::restore_state: c.restore_state(channel::read_state(in)); break;
    case Operation::open:
    case Operation::quit: break;
  }
}

}  // namespace

int main(int argc, char** argv) {
  const Arguments args = parse(argc, argv);
  if (args.channel_fd < 0 || args.parent <= 0 || args.fmu.empty()) {
    std::cerr << "marops-fmu-host: started by marops for an FMU with \"isolation\": \"process\"; not for direct use\n";
    return 2;
  }
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (::getppid() != args.parent) return 3;  // the parent ended before the line above
  channel::Region region = channel::Region::attach(args.channel_fd);
  channel::Header& h = region.header();
  std::unique_ptr<Component> component;
  std::uint32_t served = 0;
  for (;;) {
    while (!channel::wait_while_equal(h.request_sequence, served, 1'000'000'000)) {
      if (::getppid() != args.parent) return 3;
    }
    served = h.request_sequence.load(std::memory_order_acquire);
    const Operation op = h.operation;
    channel::Reader in(region.request(), std::min<std::size_t>(h.request_size, channel::area_bytes));
    channel::Writer out(region.reply(), channel::area_bytes);
    h.outcome = channel::Outcome::ok;
    try {
      if (op == Operation::open) {
        fmi::ImportOptions options;
        options.cache_directory = args.cache;
        options.log = [&region](const fmi::LogRecord& r) { append_log(region, r); };
        component = fmi::import_fmu(args.fmu, options);
      } else if (op == Operation::quit) {
        component.reset();  // frees the FMU instance and unloads the library before the reply
      } else if (component) {
        serve(*component, op, in, out);
      }
    } catch (const Error& e) {
      h.outcome = channel::Outcome::error;
      h.error_category = static_cast<std::uint32_t>(e.category());
      out = channel::Writer(region.reply(), channel::area_bytes);
      out.text(e.what());
    } catch (const std::exception& e) {
      h.outcome = channel::Outcome::error;
      h.error_category = static_cast<std::uint32_t>(ErrorCategory::model);
      out = channel::Writer(region.reply(), channel::area_bytes);
      out.text(e.what());
    }
    h.lifecycle = static_cast<std::uint32_t>(component ? component->lifecycle_state() : LifecycleState::instantiated);
    h.reply_size = static_cast<std::uint32_t>(out.size());
    h.reply_sequence.store(served, std::memory_order_release);
    channel::wake(h.reply_sequence);
    if (op == Operation::quit) return 0;
    if (op == Operation::open && !component) return 0;  // the parent has the reason; nothing to serve
  }
}
