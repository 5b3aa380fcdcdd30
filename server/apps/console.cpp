#include "console.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <deque>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <iostream>
#include <mutex>
#include <ostream>
#include <thread>

#include <nlohmann/json.hpp>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include "marops/config/json_reader.hpp"
#include "marops/core/error.hpp"
#include "marops/core/math/constants.hpp"
#include "marops/core/math/percentile.hpp"
#include "ws_client.hpp"

namespace marops::app {

using nlohmann::json;
using clock_type = std::chrono::steady_clock;

std::vector<double> ConsoleProfile::values_at(double t_s) const {
  std::vector<double> out(variables.size(), 0.0);
  for (std::size_t v = 0; v < variables.size(); ++v) {
    const std::string& name = variables[v];
    // The last keyframe at or before t that sets the variable, and the next one after t.
    const Keyframe* before = nullptr;
    const Keyframe* after = nullptr;
    for (const auto& k : keyframes) {
      if (!k.values.count(name)) continue;
      if (k.t_s <= t_s) before = &k;
      else if (!after) after = &k;
    }
    double value = before ? before->values.at(name) : 0.0;
    if (linear && before && after && after->t_s > before->t_s) {
      const double f = (t_s - before->t_s) / (after->t_s - before->t_s);
      value = before->values.at(name) + f * (after->values.at(name) - before->values.at(name));
    }
    out[v] = value;
  }
  return out;
}

ConsoleProfile load_console_profile(const std::string& path, const std::string& default_instance) {
  const json doc = config::read_json_file(path, "console profile");
  const config::JsonReader root(doc, path);
  root.allow_keys({"description", "instance", "rate_hz", "interpolation", "keyframes"});
  ConsoleProfile p;
  const std::string instance = root.has("instance") ? root.at("instance").string("an instance name") : default_instance;
  if (const auto d = root.find("description")) p.description = d->string();
  if (const auto rate = root.find("rate_hz")) {
    p.rate_hz = rate->positive("a number in (0, 1000]");
    if (p.rate_hz > 1000) rate->expected("a number in (0, 1000]", config::JsonProblem::out_of_range);
  }
  if (const auto i = root.find("interpolation")) {
    const std::string interpolation = i->string("\"linear\" or \"step\"");
    if (interpolation != "linear" && interpolation != "step") i->expected("\"linear\" or \"step\"", config::JsonProblem::out_of_range);
    p.linear = interpolation == "linear";
  }
  const auto keyframes = root.at("keyframes");
  if (keyframes.elements().empty()) keyframes.expected("a non-empty array", config::JsonProblem::out_of_range);
  double last_t = -1.0;
  for (const auto& k : keyframes.elements()) {
    k.allow_keys({"t_s", "values", "description"});
    const auto t = k.at("t_s");
    ConsoleProfile::Keyframe frame;
    frame.t_s = t.non_negative("a number of seconds >= 0");
    if (frame.t_s < last_t) t.expected("a time >= the previous keyframe's (" + std::to_string(last_t) + " s)", config::JsonProblem::out_of_range);
    last_t = frame.t_s;
    for (const auto& [key, value] : k.at("values").members()) {
      const std::string name = key.find('.') == std::string::npos ? instance + "." + key : key;
      frame.values[name] = value.number("a finite number");
      if (std::find(p.variables.begin(), p.variables.end(), name) == p.variables.end()) p.variables.push_back(name);
    }
    p.keyframes.push_back(std::move(frame));
  }
  return p;
}

std::string format_status_line(const ConsoleStatus& st) {
  std::ostringstream line;
  line << std::fixed << "set-points";
  for (std::size_t i = 0; i < st.setpoint_names.size(); ++i) {
    line << " " << st.setpoint_names[i] << " ";
    if (i < st.setpoints.size() && std::isfinite(st.setpoints[i])) line << std::setprecision(3) << st.setpoints[i];
    else line << "-";
  }
  if (st.joints.size() == 4) {
    line << " | slew " << std::setprecision(1) << math::rad_to_deg(st.joints[0]) << " deg" << std::setprecision(3);
    for (std::size_t k = 1; k < 4; ++k) line << " cl" << k << " " << st.joints[k] << " m";
  }
  line << " | rt ";
  if (st.round_trip_s >= 0) line << std::setprecision(1) << st.round_trip_s * 1e3 << " ms";
  else line << "-";
  line << " | alarms ";
  if (st.alarms.empty()) line << "none";
  for (std::size_t i = 0; i < st.alarms.size(); ++i) line << (i ? "," : "") << st.alarms[i];
  if (!st.refused.empty()) line << " | refused: " << st.refused;
  return line.str();
}

namespace {

// Raw, non-blocking terminal input for --keys; restores the terminal on destruction.
class RawTerminal {
 public:
  RawTerminal() {
    active_ = isatty(STDIN_FILENO) && tcgetattr(STDIN_FILENO, &saved_) == 0;
    if (!active_) return;
    termios raw = saved_;
    raw.c_lflag &= static_cast<tcflag_t>(~(ICANON | ECHO));
    raw.c_cc[VMIN] = 0;
    raw.c_cc[VTIME] = 0;
    tcsetattr(STDIN_FILENO, TCSANOW, &raw);
  }
  ~RawTerminal() {
    if (active_) tcsetattr(STDIN_FILENO, TCSANOW, &saved_);
  }
  int read_key() {
    pollfd p{STDIN_FILENO, POLLIN, 0};
    if (poll(&p, 1, 0) <= 0) return -1;
    char c = 0;
    return ::read(STDIN_FILENO, &c, 1) == 1 ? static_cast<unsigned char>(c) : -1;
  }

 private:
  termios saved_{};
  bool active_ = false;
};

}  // namespace

ConsoleReport run_console(const ConsoleOptions& options, std::ostream& log) {
  ConsoleProfile profile;
  if (!options.profile.empty()) {
    profile = load_console_profile(options.profile, options.instance);
  } else if (options.keys) {
    for (const char* v : {"craneSetPoint1[1]", "craneSetPoint1[2]", "craneSetPoint1[3]", "craneSetPoint1[4]", "winchSetPoint"}) {
      profile.variables.push_back(options.instance + "." + v);
    }
  } else {
    throw std::runtime_error("the console needs --profile FILE or --keys");
  }
  const double rate_hz = options.rate_hz > 0 ? options.rate_hz : profile.rate_hz;
  const std::size_t n = profile.variables.size();

  client::Client client;
  client.connect(options.url);
  const json welcome = client.hello(options.name, options.token);
  const auto& inputs = welcome["operator_inputs"];
  for (const auto& v : profile.variables) {
    if (std::find(inputs.begin(), inputs.end(), v) == inputs.end()) {
      throw std::runtime_error("'" + v + "' is not an operator input of the server's scenario '" +
                               welcome["scenario"]["name"].get<std::string>() + "'");
    }
  }

  // Round-trip bookkeeping, shared with the client's network thread (observer).
  struct Pending {
    double value;
    clock_type::time_point sent;
  };
  std::mutex mutex;
  std::vector<std::deque<Pending>> pending(n);
  std::vector<double> latencies;
  latencies.reserve(100000);
  ConsoleReport report;
  std::int64_t last_step = -1;
  int decimation = 1;
  std::vector<std::size_t> column(n, 0);  // telemetry column of each profile variable

  // The keyboard console also watches the crane's joints (state[1..4]) for its status line, when the scenario has them.
  std::vector<std::string> watched = profile.variables;
  std::vector<std::string> joint_names;
  if (options.keys) {
    for (int k = 1; k <= 4; ++k) joint_names.push_back(options.instance + ".state[" + std::to_string(k) + "]");
    const auto& all = welcome["variables"];
    const bool present = std::all_of(joint_names.begin(), joint_names.end(), [&](const std::string& name) {
      return std::any_of(all.begin(), all.end(), [&](const json& v) { return v.value("name", "") == name; });
    });
    if (present) watched.insert(watched.end(), joint_names.begin(), joint_names.end());
    else joint_names.clear();
  }
  ConsoleStatus status;
  for (const auto& v : profile.variables) status.setpoint_names.push_back(v.substr(v.find('.') + 1));
  status.setpoints.assign(n, std::nan(""));
  std::vector<std::size_t> joint_column(joint_names.size(), 0);
  client.send(json{{"type", "subscribe"}, {"id", "sub"}, {"variables", watched}});
  const auto subscribed = client.wait_reply("sub", std::chrono::seconds(5));
  if (!subscribed || subscribed->message["type"] != "subscribed") {
    throw std::runtime_error("subscribe refused: " + (subscribed ? subscribed->message.dump() : std::string("no reply")));
  }
  decimation = subscribed->message["decimation"].get<int>();
  const auto& names = subscribed->message["variables"];
  for (std::size_t v = 0; v < n; ++v) {
    column[v] = static_cast<std::size_t>(std::find(names.begin(), names.end(), profile.variables[v]) - names.begin());
  }
  for (std::size_t k = 0; k < joint_names.size(); ++k) {
    joint_column[k] = static_cast<std::size_t>(std::find(names.begin(), names.end(), joint_names[k]) - names.begin());
  }
  client.send(json{{"type", "control_acquire"}, {"id", "acquire"}, {"token", options.token}});
  const auto acquired = client.wait_reply("acquire", std::chrono::seconds(5));
  if (!acquired || acquired->message["type"] != "control") {
    throw std::runtime_error("control refused: " + (acquired ? acquired->message.dump() : std::string("no reply")));
  }
  log << "console: connected to " << options.url << " (" << welcome["scenario"]["name"].get<std::string>()
      << "), controlling " << n << " set-points at " << rate_hz << " Hz\n";

  client.set_observer([&](const client::Received& r) {
    const json& m = r.message;
    const std::string type = m.value("type", "");
    std::lock_guard<std::mutex> lock(mutex);
    if (type == "error") {
      ++report.errors;
      if (report.first_error.empty()) report.first_error = m.dump();
      status.refused = m.value("message", m.dump());
      return false;
    }
    if (type == "alarm") {
      const std::string name = m.value("name", "");
      auto& active = status.alarms;
      active.erase(std::remove(active.begin(), active.end(), name), active.end());
      if (m.value("active", false)) active.push_back(name);
      return false;
    }
    if (type != "telemetry") return type != "status";  // keep other messages (acks, alarms) in the queue
    ++report.telemetry_frames;
    const std::int64_t step = m["step"].get<std::int64_t>();
    if (last_step >= 0 && step > last_step + decimation) report.step_gaps += (step - last_step) / decimation - 1;
    last_step = step;
    report.frames_dropped_by_server = m["dropped"].get<std::int64_t>();
    const auto& values = m["values"];
    status.joints.clear();
    for (std::size_t k = 0; k < joint_column.size(); ++k) {
      const bool known = joint_column[k] < values.size() && values[joint_column[k]].is_number();
      status.joints.push_back(known ? values[joint_column[k]].get<double>() : std::nan(""));
    }
    for (std::size_t v = 0; v < n; ++v) {
      if (column[v] >= values.size() || !values[column[v]].is_number()) continue;
      const double shown = values[column[v]].get<double>();
      status.setpoints[v] = shown;
      auto& q = pending[v];
      // The newest pending value equal to what the frame shows; older ones were superseded before a step boundary.
      for (std::size_t k = q.size(); k-- > 0;) {
        if (q[k].value == shown) {
          latencies.push_back(std::chrono::duration<double>(r.at - q[k].sent).count());
          status.round_trip_s = latencies.back();
          q.erase(q.begin(), q.begin() + static_cast<long>(k) + 1);
          break;
        }
      }
    }
    return false;
  });

  std::vector<double> last_sent(n, std::nan(""));
  std::vector<double> keyboard(n, 0.0);
  const auto send_values = [&](const std::vector<double>& values) {
    json m{{"type", "setpoint"}};
    json v = json::object();
    const auto now = clock_type::now();
    {
      std::lock_guard<std::mutex> lock(mutex);
      for (std::size_t i = 0; i < n; ++i) {
        v[profile.variables[i]] = values[i];
        if (!(values[i] == last_sent[i])) {
          pending[i].push_back({values[i], now});
          if (pending[i].size() > 1000) pending[i].pop_front();
          last_sent[i] = values[i];
        }
      }
      ++report.setpoints_sent;
    }
    m["values"] = std::move(v);
    client.send(m);
  };

  // Benchmark load: observers subscribed at the full step rate, counting what they receive.
  struct ObserverCounts {
    std::atomic<std::int64_t> frames{0}, values{0}, dropped{0};
  };
  std::vector<std::unique_ptr<client::Client>> observers;
  auto counts = std::make_shared<ObserverCounts>();
  const std::vector<std::string> observe = options.observe_patterns.empty() ? profile.variables : options.observe_patterns;
  for (int i = 0; i < options.observers; ++i) {
    auto o = std::make_unique<client::Client>();
    o->connect(options.url);
    o->hello("observer-" + std::to_string(i + 1), options.token);
    o->send(json{{"type", "subscribe"}, {"id", "sub"}, {"variables", observe}});
    const auto r = o->wait_reply("sub", std::chrono::seconds(5));
    if (!r || r->message["type"] != "subscribed") throw std::runtime_error("observer subscribe refused: " + (r ? r->message.dump() : std::string("no reply")));
    o->set_observer([counts](const client::Received& m) {
      if (m.message.value("type", "") != "telemetry") return false;
      counts->frames.fetch_add(1, std::memory_order_relaxed);
      counts->values.fetch_add(static_cast<std::int64_t>(m.message["values"].size()), std::memory_order_relaxed);
      counts->dropped.store(m.message["dropped"].get<std::int64_t>(), std::memory_order_relaxed);
      return false;
    });
    observers.push_back(std::move(o));
  }
  const auto observe_start = clock_type::now();

  // Absolute schedule: tick k is due at start + k / rate (no drift).
  const auto start = clock_type::now();
  const auto period = std::chrono::duration<double>(1.0 / rate_hz);
  RawTerminal terminal;
  if (options.keys) {
    log << "keys: a/d slew, w/s boom, i/k jib, j/l telescope, u/o winch (each press steps by 0.25), space: all zero, q: quit\n";
  }
  for (std::int64_t tick = 0;; ++tick) {
    const double t = static_cast<double>(tick) / rate_hz;
    if (!client.is_open()) throw std::runtime_error("the server closed the connection");
    if (options.keys) {
      bool quit = false;
      for (int key = terminal.read_key(); key >= 0; key = terminal.read_key()) {
        static const char* const minus = "awiju";
        static const char* const plus = "dskjo";
        if (key == 'q') quit = true;
        if (key == ' ') std::fill(keyboard.begin(), keyboard.end(), 0.0);
        for (std::size_t a = 0; a < 5 && a < n; ++a) {
          if (key == minus[a]) keyboard[a] = std::max(-1.0, keyboard[a] - 0.25);
          if (key == plus[a]) keyboard[a] = std::min(1.0, keyboard[a] + 0.25);
        }
      }
      if (quit || (options.keys_duration_s > 0 && t > options.keys_duration_s)) break;
      send_values(keyboard);
      // The live status line, about 4 times a second, overwritten in place.
      if (tick % std::max<std::int64_t>(1, static_cast<std::int64_t>(rate_hz / 4)) == 0) {
        std::string line;
        {
          std::lock_guard<std::mutex> lock(mutex);
          line = format_status_line(status);
        }
        log << "\r" << line << "\x1b[K" << std::flush;
      }
    } else {
      if (t > profile.duration_s()) break;
      send_values(profile.values_at(t));
    }
    std::this_thread::sleep_until(start + std::chrono::duration_cast<clock_type::duration>(period * static_cast<double>(tick + 1)));
  }
  if (options.keys) log << "\n";
  // Leave the crane still, let the last frames arrive, give the lease back.
  send_values(std::vector<double>(n, 0.0));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  client.send(json{{"type", "control_release"}, {"id", "release"}});
  client.wait_reply("release", std::chrono::seconds(2));
  report.observers = options.observers;
  report.observe_seconds = std::chrono::duration<double>(clock_type::now() - observe_start).count();
  report.observer_frames = counts->frames.load();
  report.observer_values = counts->values.load();
  for (auto& o : observers) {
    o->set_observer({});
    o->close();
  }
  observers.clear();
  report.observer_dropped = counts->dropped.load();
  client.set_observer({});
  client.send(json{{"type", "status"}, {"id", "final-status"}});
  if (const auto st = client.wait_reply("final-status", std::chrono::seconds(2)); st && st->message["type"] == "status") {
    report.server_lateness_p50_s = st->message["lateness_s"]["p50"].get<double>();
    report.server_lateness_p99_s = st->message["lateness_s"]["p99"].get<double>();
    report.server_lateness_max_s = st->message["lateness_s"]["max"].get<double>();
    report.server_overruns = st->message["overruns"].get<std::int64_t>();
    report.server_rtf_total = st->message["rtf"]["total"].get<double>();
  }
  client.close();

  std::lock_guard<std::mutex> lock(mutex);
  report.latency_samples = static_cast<std::int64_t>(latencies.size());
  if (!latencies.empty()) {
    std::sort(latencies.begin(), latencies.end());
    report.latency_p50_s = math::percentile_of_sorted(latencies, 0.50);
    report.latency_p99_s = math::percentile_of_sorted(latencies, 0.99);
    report.latency_max_s = latencies.back();
  }
  return report;
}

void print_console_report(const ConsoleReport& r, std::ostream& out) {
  out << "console: " << r.setpoints_sent << " set-point messages sent, " << r.telemetry_frames << " telemetry frames received\n";
  out << "round trip (set-point sent -> telemetry shows it applied): " << r.latency_samples << " samples, p50 "
      << r.latency_p50_s * 1e3 << " ms, p99 " << r.latency_p99_s * 1e3 << " ms, max " << r.latency_max_s * 1e3 << " ms\n";
  out << "lost telemetry frames: " << r.step_gaps << " (gaps in the step sequence; of them dropped by the server for a full send buffer: "
      << r.frames_dropped_by_server << ")\n";
  if (r.observers > 0) {
    out << "observers: " << r.observers << ", telemetry " << static_cast<double>(r.observer_frames) / r.observe_seconds
        << " frames/s, " << static_cast<double>(r.observer_values) / r.observe_seconds << " values/s in total\n";
  }
  out << "server pacing: lateness p50 " << r.server_lateness_p50_s * 1e3 << " ms, p99 " << r.server_lateness_p99_s * 1e3
      << " ms, max " << r.server_lateness_max_s * 1e3 << " ms, overruns " << r.server_overruns << ", total rtf "
      << r.server_rtf_total << "\n";
  if (r.errors) out << "errors from the server: " << r.errors << " (first: " << r.first_error << ")\n";
}

}  // namespace marops::app
