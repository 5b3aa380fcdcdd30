#include "marops/core/pacer.hpp"

#include <algorithm>
#include <string>
#include <thread>
#include <vector>

#include "marops/core/error.hpp"
#include "marops/core/math/percentile.hpp"

namespace marops {

using namespace std::chrono;

namespace {

class SteadyPacerClock : public PacerClock {
 public:
  time_point now() override { return steady_clock::now(); }
  void sleep_until(time_point t) override { std::this_thread::sleep_until(t); }
};

constexpr auto relaxed = std::memory_order_relaxed;

}  // namespace

PacerClock& steady_pacer_clock() {
  static SteadyPacerClock clock;
  return clock;
}

PacerWait plan_wait(PacerClock::time_point now, PacerClock::time_point due, nanoseconds spin) {
  PacerWait w;
  if (now >= due) return w;
  const auto spin_from = due - duration_cast<PacerClock::time_point::duration>(spin);
  if (now < spin_from) {
    w.sleep = true;
    w.sleep_until = spin_from;
  }
  w.spin = spin > nanoseconds::zero();
  return w;
}

RealTimePacer::RealTimePacer(PacerOptions options)
    : clock_(options.clock ? options.clock : &steady_pacer_clock()),
      tolerance_(options.overrun_tolerance),
      spin_(options.spin),
      factor_(options.target_factor) {
  if (!(factor_ >= 0.0)) throw_usage("real-time factor must be >= 0");
  if (spin_ < nanoseconds::zero() || spin_ > max_pacer_spin) {
    throw_usage("pacer spin must be within 0.." + std::to_string(max_pacer_spin.count()) + " us, got " +
                std::to_string(duration_cast<microseconds>(spin_).count()) + " us");
  }
  published_factor_.store(factor_, relaxed);
}

RealTimePacer::RealTimePacer(double target_factor, nanoseconds overrun_tolerance)
    : RealTimePacer(PacerOptions{target_factor, overrun_tolerance, nanoseconds::zero(), nullptr}) {}

void RealTimePacer::anchor(time_ns sim_time) {
  const auto now = clock_->now();
  wall_anchor_ = now;
  sim_anchor_ = sim_time;
  segment_wall_start_ = now;
  segment_sim_start_ = sim_time;
  last_sim_ = sim_time;
  window_count_ = 0;
  window_next_ = 0;
  window_span_ = 0;
}

void RealTimePacer::close_segment(clock::time_point now) {
  if (!started_ || paused_) return;
  active_wall_s_ += duration<double>(now - segment_wall_start_).count();
  active_sim_s_ += to_seconds(last_sim_ - segment_sim_start_);
  published_total_.store(active_wall_s_ > 0 ? active_sim_s_ / active_wall_s_ : 0.0, relaxed);
}

void RealTimePacer::start(time_ns sim_time) {
  started_ = true;
  paused_ = false;
  anchor(sim_time);
}

void RealTimePacer::set_target_factor(double factor, time_ns sim_time) {
  if (!(factor >= 0.0)) throw_usage("real-time factor must be >= 0");
  close_segment(clock_->now());
  factor_ = factor;
  published_factor_.store(factor, relaxed);
  anchor(sim_time);
}

void RealTimePacer::pause() {
  if (paused_ || !started_) return;
  close_segment(clock_->now());
  paused_ = true;
}

void RealTimePacer::resume(time_ns sim_time) {
  started_ = true;
  paused_ = false;
  anchor(sim_time);
}

void RealTimePacer::wait_until(time_ns sim_time) {
  if (!started_) start(sim_time);
  const bool paced = factor_ > 0.0;
  const auto due = wall_anchor_ + duration_cast<clock::duration>(
                                      duration<double>(to_seconds(sim_time - sim_anchor_) / (paced ? factor_ : 1.0)));
  if (paced) {
    const PacerWait w = plan_wait(clock_->now(), due, spin_);
    if (w.sleep) clock_->sleep_until(w.sleep_until);  // absolute: no drift accumulates
    if (w.spin) {
      const auto spin_start = clock_->now();
      auto t = spin_start;
      while (t < due) t = clock_->now();  // busy: no yield, no pause; bounded by the spin budget
      spin_s_ += duration<double>(t - spin_start).count();
    }
  }
  const auto after = clock_->now();
  // Lateness: how far after its due time the step boundary was passed (sleep overshoot included).
  record(after, sim_time, paced ? std::max(0.0, duration<double>(after - due).count()) : 0.0, paced);
}

void RealTimePacer::record(clock::time_point after, time_ns sim_time, double late_s, bool paced) {
  last_sim_ = sim_time;
  window_[window_next_] = {after, sim_time};
  const std::size_t newest = window_next_;
  window_next_ = (window_next_ + 1) % window_size;
  window_count_ = std::min(window_count_ + 1, window_size);
  window_span_ = std::min(window_span_ + 1, window_count_);
  auto oldest = [&] { return (newest + window_size + 1 - window_span_) % window_size; };
  while (window_span_ > 2 && window_[newest].first - window_[oldest()].first > seconds(1)) --window_span_;
  if (window_span_ >= 2) {
    const double dw = duration<double>(window_[newest].first - window_[oldest()].first).count();
    const double ds = to_seconds(window_[newest].second - window_[oldest()].second);
    published_rolling_.store(dw > 0 ? ds / dw : 0.0, relaxed);
  }
  const double wall = active_wall_s_ + duration<double>(after - segment_wall_start_).count();
  const double sim = active_sim_s_ + to_seconds(sim_time - segment_sim_start_);
  published_total_.store(wall > 0 ? sim / wall : 0.0, relaxed);
  published_spin_.store(spin_s_, relaxed);
  if (!paced) return;
  lateness_[lateness_next_].store(static_cast<float>(late_s), relaxed);
  lateness_next_ = (lateness_next_ + 1) % lateness_window;
  if (lateness_count_.load(relaxed) < lateness_window) lateness_count_.store(lateness_count_.load(relaxed) + 1, relaxed);
  if (late_s > published_max_.load(relaxed)) published_max_.store(late_s, relaxed);
  if (late_s > duration<double>(tolerance_).count()) overruns_.store(overruns_.load(relaxed) + 1, relaxed);
  paced_steps_.store(paced_steps_.load(relaxed) + 1, relaxed);
}

double RealTimePacer::target_factor() const { return published_factor_.load(relaxed); }

PacerStatistics RealTimePacer::statistics() const {
  PacerStatistics s;
  s.target_factor = published_factor_.load(relaxed);
  s.total_factor = published_total_.load(relaxed);
  s.rolling_factor = published_rolling_.load(relaxed);
  const std::size_t n = lateness_count_.load(relaxed);
  if (n > 0) {
    std::vector<double> sorted(n);
    for (std::size_t k = 0; k < n; ++k) sorted[k] = lateness_[k].load(relaxed);
    std::sort(sorted.begin(), sorted.end());
    s.lateness_p50_s = math::percentile_of_sorted(sorted, 0.50);
    s.lateness_p99_s = math::percentile_of_sorted(sorted, 0.99);
  }
  s.lateness_max_s = published_max_.load(relaxed);
  s.overruns = overruns_.load(relaxed);
  s.paced_steps = paced_steps_.load(relaxed);
  s.spin_s = published_spin_.load(relaxed);
  return s;
}

}  // namespace marops
