#include "marops/core/pacer.hpp"

#include <algorithm>
#include <thread>
#include <vector>

#include "marops/core/error.hpp"
#include "marops/core/math/percentile.hpp"

namespace marops {

using namespace std::chrono;

RealTimePacer::RealTimePacer(double target_factor, nanoseconds overrun_tolerance)
    : factor_(target_factor), tolerance_(overrun_tolerance) {
  if (!(target_factor >= 0.0)) throw_usage("real-time factor must be >= 0");
}

void RealTimePacer::anchor(time_ns sim_time) {
  const auto now = clock::now();
  wall_anchor_ = now;
  sim_anchor_ = sim_time;
  segment_wall_start_ = now;
  segment_sim_start_ = sim_time;
  last_sim_ = sim_time;
  window_count_ = 0;
  window_next_ = 0;
}

void RealTimePacer::start(time_ns sim_time) {
  std::lock_guard<std::mutex> lock(mutex_);
  started_ = true;
  paused_ = false;
  anchor(sim_time);
}

void RealTimePacer::set_target_factor(double factor, time_ns sim_time) {
  if (!(factor >= 0.0)) throw_usage("real-time factor must be >= 0");
  std::lock_guard<std::mutex> lock(mutex_);
  // Close the current segment's totals, then re-anchor.
  if (started_ && !paused_) {
    active_wall_s_ += duration<double>(clock::now() - segment_wall_start_).count();
    active_sim_s_ += to_seconds(last_sim_ - segment_sim_start_);
  }
  factor_ = factor;
  anchor(sim_time);
}

void RealTimePacer::pause() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (paused_ || !started_) return;
  active_wall_s_ += duration<double>(clock::now() - segment_wall_start_).count();
  active_sim_s_ += to_seconds(last_sim_ - segment_sim_start_);
  paused_ = true;
}

void RealTimePacer::resume(time_ns sim_time) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!started_) started_ = true;
  paused_ = false;
  anchor(sim_time);
}

void RealTimePacer::wait_until(time_ns sim_time) {
  clock::time_point due;
  double factor;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!started_) {
      started_ = true;
      anchor(sim_time);
    }
    factor = factor_;
    due = wall_anchor_ + duration_cast<clock::duration>(
                             duration<double>(to_seconds(sim_time - sim_anchor_) / (factor > 0 ? factor : 1.0)));
  }
  if (factor > 0.0) {
    const auto now = clock::now();
    if (now < due) std::this_thread::sleep_until(due);  // absolute: no drift accumulates
  }
  const auto after = clock::now();
  std::lock_guard<std::mutex> lock(mutex_);
  last_sim_ = sim_time;
  window_[window_next_] = {after, sim_time};
  window_next_ = (window_next_ + 1) % window_size;
  window_count_ = std::min(window_count_ + 1, window_size);
  if (factor > 0.0) {
    // Lateness: how far after its due time the step boundary was passed (sleep overshoot included).
    const double late_s = std::max(0.0, duration<double>(after - due).count());
    lateness_[lateness_next_] = static_cast<float>(late_s);
    lateness_next_ = (lateness_next_ + 1) % lateness_size;
    lateness_count_ = std::min(lateness_count_ + 1, lateness_size);
    lateness_max_s_ = std::max(lateness_max_s_, late_s);
    if (after - due > tolerance_) ++overruns_;
    ++paced_steps_;
  }
}

double RealTimePacer::target_factor() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return factor_;
}

PacerStatistics RealTimePacer::statistics() const {
  std::lock_guard<std::mutex> lock(mutex_);
  PacerStatistics s;
  s.target_factor = factor_;
  double wall = active_wall_s_, sim = active_sim_s_;
  if (started_ && !paused_) {
    wall += duration<double>(clock::now() - segment_wall_start_).count();
    sim += to_seconds(last_sim_ - segment_sim_start_);
  }
  s.total_factor = wall > 0 ? sim / wall : 0.0;
  // Rolling: from the oldest sample in the window that is at most ~1 s old.
  if (window_count_ >= 2) {
    const std::size_t newest = (window_next_ + window_size - 1) % window_size;
    std::size_t oldest = (window_next_ + window_size - window_count_) % window_size;
    for (std::size_t k = 0; k + 1 < window_count_; ++k) {
      if (duration<double>(window_[newest].first - window_[oldest].first).count() <= 1.0) break;
      oldest = (oldest + 1) % window_size;
    }
    const double dw = duration<double>(window_[newest].first - window_[oldest].first).count();
    const double ds = to_seconds(window_[newest].second - window_[oldest].second);
    s.rolling_factor = dw > 0 ? ds / dw : 0.0;
  }
  if (lateness_count_ > 0) {
    std::vector<double> sorted(lateness_.begin(), lateness_.begin() + static_cast<long>(lateness_count_));
    std::sort(sorted.begin(), sorted.end());
    s.lateness_p50_s = math::percentile_of_sorted(sorted, 0.50);
    s.lateness_p99_s = math::percentile_of_sorted(sorted, 0.99);
  }
  s.lateness_max_s = lateness_max_s_;
  s.overruns = overruns_;
  s.paced_steps = paced_steps_;
  return s;
}

}  // namespace marops
