#pragma once
// Real-time pacer: keeps simulation time in step with the wall clock at a target real-time factor (rtf; simulated
// seconds per wall second; 0 = as fast as possible). It sleeps until wall0 + (t - t0) / rtf against an absolute anchor
// (no drift), re-anchors on a change of factor or a pause, and measures lateness (how far behind its due time a step
// boundary was reached), overruns (steps reached late by more than one base step... counted when lateness > 0),
// and the total and rolling real-time factor. Lateness percentiles follow marops/core/math/percentile.hpp.
#include <array>
#include <chrono>
#include <cstdint>
#include <mutex>

#include "marops/core/time.hpp"

namespace marops {

struct PacerStatistics {
  double target_factor = 0.0;
  double total_factor = 0.0;    // simulated time / wall time since start (pauses excluded)
  double rolling_factor = 0.0;  // over the last ~1 s of wall time
  double lateness_p50_s = 0.0;
  double lateness_p99_s = 0.0;
  double lateness_max_s = 0.0;
  std::int64_t overruns = 0;    // steps whose boundary was reached after its due time by more than the tolerance
  std::int64_t paced_steps = 0;
};

class RealTimePacer {
 public:
  using clock = std::chrono::steady_clock;
  // overrun_tolerance: lateness below it is not counted as an overrun (scheduler jitter).
  explicit RealTimePacer(double target_factor = 1.0, std::chrono::nanoseconds overrun_tolerance = std::chrono::milliseconds(1));

  void start(time_ns sim_time);                  // anchors
  void set_target_factor(double factor, time_ns sim_time);  // re-anchors; factor >= 0
  void pause();
  void resume(time_ns sim_time);                 // re-anchors
  // Called after a step reached sim_time: sleeps until its due wall time (or records lateness). Does not allocate.
  void wait_until(time_ns sim_time);
  double target_factor() const;
  PacerStatistics statistics() const;  // thread-safe

 private:
  void anchor(time_ns sim_time);
  mutable std::mutex mutex_;
  double factor_;
  std::chrono::nanoseconds tolerance_;
  clock::time_point wall_anchor_{};
  time_ns sim_anchor_ = 0;
  bool paused_ = false;
  bool started_ = false;
  // totals over active (unpaused) periods
  double active_wall_s_ = 0.0;
  double active_sim_s_ = 0.0;
  clock::time_point segment_wall_start_{};
  time_ns segment_sim_start_ = 0;
  time_ns last_sim_ = 0;
  // rolling window of (wall, sim) samples
  static constexpr std::size_t window_size = 256;
  std::array<std::pair<clock::time_point, time_ns>, window_size> window_{};
  std::size_t window_next_ = 0;
  std::size_t window_count_ = 0;
  // lateness ring buffer for percentiles
  static constexpr std::size_t lateness_size = 8192;
  std::array<float, lateness_size> lateness_{};
  std::size_t lateness_next_ = 0;
  std::size_t lateness_count_ = 0;
  double lateness_max_s_ = 0.0;
  std::int64_t overruns_ = 0;
  std::int64_t paced_steps_ = 0;
};

}  // namespace marops
