#include "marops/core/execution.hpp"

#include <chrono>
#include <cmath>
#include <map>
#include <sstream>

#include "marops/core/error.hpp"
#include "marops/core/exact_integer.hpp"

namespace marops {

Execution::Execution(std::unique_ptr<System> system, time_ns base_step, time_ns start_time)
    : system_(std::move(system)),
      base_step_(base_step),
      start_time_(start_time),
      time_(start_time),
      inbox_(std::make_shared<CommandInbox>()) {
  if (!system_) throw_usage("Execution needs a system");
  if (base_step_ <= 0) throw_config("base step must be > 0");
  if (!system_->built()) system_->build();
  drained_.reserve(64);
}

void Execution::add_event(const TimedEvent& event) {
  const std::string where = event.origin.empty() ? std::string() : event.origin + ": ";
  if (initialized_) throw_usage("add_event after initialize()");
  VariableHandle h;
  try {
    h = system_->resolve(event.variable);
  } catch (const Error& e) {
    throw_config(where + e.what());
  }
  if (h.causality != Causality::input && h.causality != Causality::parameter) {
    throw_config(where + "event target '" + event.variable + "' is " + to_string(h.causality) +
                 ", expected an input or a parameter");
  }
  if (h.causality == Causality::parameter && system_->variable(h).variability != Variability::tunable) {
    throw_config(where + "event target '" + event.variable + "' is a fixed parameter; only inputs and tunable parameters change during a run");
  }
  if (h.type == VariableType::string) throw_config(where + "event target '" + event.variable + "' is a string");
  if (event.time < start_time_) throw_config(where + "event time is before the start time");
  if ((event.time - start_time_) % base_step_ != 0) {
    throw_config(where + "event time " + std::to_string(to_seconds(event.time)) +
                 " s is not a multiple of the base step " + std::to_string(to_seconds(base_step_)) + " s");
  }
  if (event.kind == TimedEvent::Kind::ramp && event.duration <= 0) throw_config(where + "ramp duration must be > 0");
  if (!std::isfinite(event.value)) throw_config(where + "event value must be finite");
  events_.push_back(EventState{event, h, 0.0, false, false});
}

void Execution::add_observer(std::shared_ptr<Observer> observer) {
  observers_.push_back(std::move(observer));
  if (initialized_) observers_.back()->on_start(*this);
}

void Execution::use_inbox(std::shared_ptr<CommandInbox> inbox) {
  if (initialized_) throw_usage("use_inbox after initialize()");
  if (!inbox) throw_usage("use_inbox needs an inbox");
  inbox_ = std::move(inbox);
}

void Execution::prepare_transfer() {
  // Group connection sources per (instance, type) so each source component is read with one batched call, and
  // targets per (instance, type) so each target component is written with one batched call.
  std::map<std::pair<std::size_t, int>, std::size_t> source_group, target_group;
  std::map<std::tuple<std::size_t, int, value_ref>, std::size_t> source_slot;
  sources_.clear();
  targets_.clear();
  connected_.assign(system_->size(), std::vector<std::vector<char>>(4));
  std::size_t slots = 0;
  for (const auto& c : system_->resolved_connections()) {
    const auto skey = std::make_tuple(c.from.instance, static_cast<int>(c.from.type), c.from.reference);
    auto sit = source_slot.find(skey);
    if (sit == source_slot.end()) {
      const auto gkey = std::make_pair(c.from.instance, static_cast<int>(c.from.type));
      auto git = source_group.find(gkey);
      if (git == source_group.end()) {
        git = source_group.emplace(gkey, sources_.size()).first;
        sources_.push_back(SourceGroup{c.from.instance, c.from.type, {}, 0});
      }
      sources_[git->second].refs.push_back(c.from.reference);
      sit = source_slot.emplace(skey, 0).first;
    }
    (void)slots;
  }
  // Lay the source buffer out group after group.
  std::size_t offset = 0;
  for (auto& g : sources_) {
    g.buffer_offset = offset;
    for (std::size_t i = 0; i < g.refs.size(); ++i) {
      source_slot[std::make_tuple(g.instance, static_cast<int>(g.type), g.refs[i])] = offset + i;
    }
    offset += g.refs.size();
  }
  source_values_.assign(offset, 0.0);
  std::size_t largest = 0;
  for (const auto& c : system_->resolved_connections()) {
    const auto gkey = std::make_pair(c.to.instance, static_cast<int>(c.to.type));
    auto git = target_group.find(gkey);
    if (git == target_group.end()) {
      git = target_group.emplace(gkey, targets_.size()).first;
      targets_.push_back(TargetGroup{c.to.instance, c.to.type, {}, {}, {}, {}});
    }
    auto& g = targets_[git->second];
    g.refs.push_back(c.to.reference);
    g.source_slots.push_back(source_slot.at(std::make_tuple(c.from.instance, static_cast<int>(c.from.type), c.from.reference)));
    g.factors.push_back(c.factor);
    g.offsets.push_back(c.offset);
    largest = std::max(largest, g.refs.size());
    auto& flags = connected_[c.to.instance][static_cast<int>(c.to.type)];
    if (flags.size() <= c.to.reference) flags.resize(c.to.reference + 1, 0);
    flags[c.to.reference] = 1;
  }
  for (const auto& g : sources_) largest = std::max(largest, g.refs.size());
  target_values_.assign(largest, 0.0);
  integer_scratch_.assign(largest, 0);
  boolean_scratch_.assign(largest, 0);
  stepped_.assign(system_->size(), 1);
}

bool Execution::is_connected_input(const VariableHandle& h) const {
  if (connected_.empty()) return false;
  const auto& flags = connected_.at(h.instance)[static_cast<int>(h.type)];
  return h.reference < flags.size() && flags[h.reference] != 0;
}

void Execution::transfer(bool all_sources) {
  // Gather: read the outputs of every component that stepped (others' outputs did not change).
  for (const auto& g : sources_) {
    if (!all_sources && !stepped_[g.instance]) continue;
    const Component& c = system_->component(g.instance);
    double* dst = source_values_.data() + g.buffer_offset;
    const std::size_t n = g.refs.size();
    switch (g.type) {
      case VariableType::real: c.get_real(g.refs.data(), n, dst); break;
      case VariableType::integer:
        c.get_integer(g.refs.data(), n, integer_scratch_.data());
        for (std::size_t i = 0; i < n; ++i) dst[i] = static_cast<double>(integer_scratch_[i]);
        break;
      case VariableType::boolean:
        for (std::size_t i = 0; i < n; ++i) {
          bool b = false;
          c.get_boolean(&g.refs[i], 1, &b);
          dst[i] = b ? 1.0 : 0.0;
        }
        break;
      case VariableType::string: break;
    }
  }
  // Scatter: write every connected input, with its linear transformation.
  for (const auto& g : targets_) {
    Component& c = system_->component(g.instance);
    const std::size_t n = g.refs.size();
    for (std::size_t i = 0; i < n; ++i) target_values_[i] = g.factors[i] * source_values_[g.source_slots[i]] + g.offsets[i];
    switch (g.type) {
      case VariableType::real: c.set_real(g.refs.data(), n, target_values_.data()); break;
      case VariableType::integer:
        for (std::size_t i = 0; i < n; ++i) integer_scratch_[i] = saturating_int64(target_values_[i]);
        c.set_integer(g.refs.data(), n, integer_scratch_.data());
        break;
      case VariableType::boolean:
        for (std::size_t i = 0; i < n; ++i) {
          const bool b = target_values_[i] != 0.0;
          c.set_boolean(&g.refs[i], 1, &b);
        }
        break;
      case VariableType::string: break;
    }
  }
}

void Execution::initialize() {
  if (initialized_) throw_usage("Execution::initialize called twice");
  prepare_transfer();
  for (std::size_t i = 0; i < system_->size(); ++i) {
    try {
      system_->component(i).initialize();
    } catch (const Error& e) {
      failed_ = true;
      failure_message_ = e.what();
      throw;
    }
  }
  transfer(true);
  initialized_ = true;
  for (auto& o : observers_) o->on_start(*this);
}

double Execution::get_real(const VariableHandle& h) const {
  const Component& c = system_->component(h.instance);
  switch (h.type) {
    case VariableType::real: {
      double v = 0;
      c.get_real(&h.reference, 1, &v);
      return v;
    }
    case VariableType::integer: {
      std::int64_t v = 0;
      c.get_integer(&h.reference, 1, &v);
      return static_cast<double>(v);
    }
    case VariableType::boolean: {
      bool v = false;
      c.get_boolean(&h.reference, 1, &v);
      return v ? 1.0 : 0.0;
    }
    case VariableType::string: break;
  }
  return std::nan("");
}

void Execution::set_value(const VariableHandle& h, double value, const std::string& text_value) {
  if (is_connected_input(h)) {
    throw_config("'" + system_->name(h.instance) + "." + system_->variable(h).name +
                 "' is driven by a connection and cannot be set directly");
  }
  Component& c = system_->component(h.instance);
  switch (h.type) {
    case VariableType::real: c.set_real(&h.reference, 1, &value); break;
    case VariableType::integer: {
      const std::int64_t v = saturating_int64(value);
      c.set_integer(&h.reference, 1, &v);
      break;
    }
    case VariableType::boolean: {
      const bool v = value != 0.0;
      c.set_boolean(&h.reference, 1, &v);
      break;
    }
    case VariableType::string: c.set_string(&h.reference, 1, &text_value); break;
  }
}

void Execution::apply_commands() {
  inbox_->try_drain(drained_);  // never waits for a pushing thread: a held lock defers the commands a step
  for (const auto& cmd : drained_) set_value(cmd.target, cmd.real_value, cmd.string_value);
}

void Execution::apply_events() {
  for (auto& e : events_) {
    if (e.done || time_ < e.event.time) continue;
    if (e.event.kind == TimedEvent::Kind::set) {
      set_value(e.target, e.event.value);
      e.done = true;
      continue;
    }
    if (!e.started) {
      e.ramp_start_value = get_real(e.target);
      e.started = true;
    }
    // Exact integer fraction of the ramp elapsed at this boundary.
    const time_ns elapsed = std::min(time_ - e.event.time, e.event.duration);
    const double fraction = static_cast<double>(elapsed) / static_cast<double>(e.event.duration);
    set_value(e.target, e.ramp_start_value + fraction * (e.event.value - e.ramp_start_value));
    if (elapsed >= e.event.duration) e.done = true;
  }
}

void Execution::enable_profile() {
  profiling_ = true;
  profile_.component_s.resize(system_->size(), 0.0);
}

void Execution::step() {
  if (!initialized_) throw_usage("Execution::step before initialize()");
  if (failed_) throw_usage("Execution::step after a failure: " + failure_message_);
  using clock = std::chrono::steady_clock;
  const bool timing = profiling_;
  clock::time_point mark;
  // Adds the time since the last mark to `bucket` and moves the mark (only when profiling).
  const auto lap = [&](double& bucket) {
    const clock::time_point now = clock::now();
    bucket += std::chrono::duration<double>(now - mark).count();
    mark = now;
  };
  if (timing) mark = clock::now();
  apply_commands();
  apply_events();
  if (timing) lap(profile_.commands_and_events_s);
  // Every due component steps from the inputs set by the last transfer (the same snapshot for all).
  for (std::size_t i = 0; i < system_->size(); ++i) {
    const int m = system_->step_multiple(i);
    const bool due = step_count_ % m == 0;
    stepped_[i] = due ? 1 : 0;
    if (!due) continue;
    try {
      system_->component(i).do_step(time_, base_step_ * m);
    } catch (const Error& e) {
      failed_ = true;
      std::ostringstream m_text;
      m_text.precision(12);
      m_text << "'" << system_->name(i) << "' failed in the step at t = " << to_seconds(time_) << " s: " << e.what();
      failure_message_ = m_text.str();
      throw Error(e.category(), failure_message_);
    } catch (const std::exception& e) {
      failed_ = true;
      failure_message_ = "'" + system_->name(i) + "' failed at t = " + std::to_string(to_seconds(time_)) + " s: " + e.what();
      throw Error(ErrorCategory::model, failure_message_);
    }
    if (timing) lap(profile_.component_s[i]);
  }
  transfer(false);
  if (timing) lap(profile_.transfer_s);
  ++step_count_;
  time_ = start_time_ + step_count_ * base_step_;
  for (auto& o : observers_) o->on_step(*this);
  if (timing) {
    lap(profile_.observers_s);
    ++profile_.steps;
  }
}

void Execution::stop_observers() {
  if (observers_stopped_) return;
  observers_stopped_ = true;
  for (auto& o : observers_) o->on_stop(*this);
}

void Execution::run_until(time_ns stop_time, RealTimePacer* pacer, const std::function<void(double)>& progress) {
  if (!initialized_) initialize();
  const time_ns from = time_;
  const double span = static_cast<double>(std::max<time_ns>(1, stop_time - from));
  int last_percent = -1;
  if (pacer) pacer->start(time_);
  try {
    while (time_ < stop_time) {
      step();
      if (pacer) pacer->wait_until(time_);
      if (progress) {
        const int percent = static_cast<int>(100.0 * static_cast<double>(time_ - from) / span);
        if (percent != last_percent) {
          last_percent = percent;
          progress(percent / 100.0);
        }
      }
    }
  } catch (...) {
    stop_observers();  // flush what was recorded up to the failure
    throw;
  }
}

void Execution::terminate() {
  if (terminated_) return;
  terminated_ = true;
  stop_observers();
  for (std::size_t i = 0; i < system_->size(); ++i) {
    try {
      system_->component(i).terminate();
    } catch (...) {
      // Terminating is best effort: a component that fails to terminate must not keep the others alive.
    }
  }
}

}  // namespace marops
