#pragma once
// Real-time pacer: keeps simulation time in step with the wall clock at a target real-time factor (rtf; simulated
// seconds per wall second; 0 = as fast as possible). Each step boundary is due at wall0 + (t - t0) / rtf against an
// absolute anchor (no drift); the anchor moves on a change of factor or a pause. Waiting for a due time is a sleep to
// (due - spin) and then, when a spin budget is set, a busy wait on the clock to the due time itself, so the boundary
// is not left to the scheduler's wake-up latency (plan_wait). The pacer measures lateness (how far after its due time
// a step boundary was passed), overruns (lateness above the tolerance), the time spent spinning, and the total and
// rolling real-time factor. Lateness percentiles follow marops/core/math/percentile.hpp.
//
// Threads: one thread paces (start, set_target_factor, pause, resume, wait_until) and owns the state; statistics() and
// target_factor() may be called from any thread at any time and take no lock the pacing thread waits for: the pacing
// thread publishes every figure as an atomic after each step (a reader may see figures of two consecutive steps).
#include <array>
#include <atomic>
#include <chrono>
#include <cstdint>

#include "marops/core/time.hpp"

namespace marops {

struct PacerStatistics {
  double target_factor = 0.0;
  double total_factor = 0.0;    // simulated time / wall time since start (pauses excluded)
  double rolling_factor = 0.0;  // over the last ~1 s of wall time
  double lateness_p50_s = 0.0;  // over the last lateness_window paced steps
  double lateness_p99_s = 0.0;
  double lateness_max_s = 0.0;  // since the pacer was made
  std::int64_t overruns = 0;    // steps whose boundary was passed later than the tolerance after its due time
  std::int64_t paced_steps = 0;
  double spin_s = 0.0;          // wall time spent busy-waiting (the spin's CPU cost), since the pacer was made
};

// The clock the pacer reads and sleeps on: the steady clock in use, a hand-driven one in tests.
class PacerClock {
 public:
  using time_point = std::chrono::steady_clock::time_point;
  virtual ~PacerClock() = default;
  virtual time_point now() = 0;
  virtual void sleep_until(time_point t) = 0;
};

// std::chrono::steady_clock and std::this_thread::sleep_until.
PacerClock& steady_pacer_clock();

// The largest spin budget a pacer accepts.
inline constexpr std::chrono::microseconds max_pacer_spin{100};

// What waiting for a boundary due at `due`, seen at `now`, does: sleep until sleep_until when `sleep`, then busy-wait
// to `due` when `spin`. A boundary already due does neither; one due within the spin budget is only spun for.
struct PacerWait {
  bool sleep = false;
  PacerClock::time_point sleep_until{};
  bool spin = false;
};
PacerWait plan_wait(PacerClock::time_point now, PacerClock::time_point due, std::chrono::nanoseconds spin);

struct PacerOptions {
  double target_factor = 1.0;  // >= 0
  // Lateness up to it is not counted as an overrun (scheduler jitter).
  std::chrono::nanoseconds overrun_tolerance = std::chrono::milliseconds(1);
  // Busy-wait this long before each due time instead of sleeping (0: sleep only); 0..max_pacer_spin.
  std::chrono::nanoseconds spin{0};
  PacerClock* clock = nullptr;  // nullptr: steady_pacer_clock(); must outlive the pacer
};

class RealTimePacer {
 public:
  using clock = std::chrono::steady_clock;
  // Throws Error(usage) for a negative factor or a spin outside 0..max_pacer_spin.
  explicit RealTimePacer(PacerOptions options);
  explicit RealTimePacer(double target_factor = 1.0,
                         std::chrono::nanoseconds overrun_tolerance = std::chrono::milliseconds(1));

  void start(time_ns sim_time);                  // anchors
  void set_target_factor(double factor, time_ns sim_time);  // re-anchors; factor >= 0
  void pause();
  void resume(time_ns sim_time);                 // re-anchors
  // Called after a step reached sim_time: waits until its due wall time (or records lateness). Does not allocate
  // and takes no lock.
  void wait_until(time_ns sim_time);
  double target_factor() const;
  std::chrono::nanoseconds spin() const { return spin_; }
  PacerStatistics statistics() const;  // any thread; allocates and sorts on the caller's thread

  static constexpr std::size_t lateness_window = 8192;

 private:
  void anchor(time_ns sim_time);
  void close_segment(clock::time_point now);
  void record(clock::time_point after, time_ns sim_time, double late_s, bool paced);

  // Owned by the pacing thread.
  PacerClock* clock_;
  std::chrono::nanoseconds tolerance_;
  std::chrono::nanoseconds spin_;
  double factor_;
  clock::time_point wall_anchor_{};
  time_ns sim_anchor_ = 0;
  bool paused_ = false;
  bool started_ = false;
  double active_wall_s_ = 0.0;  // totals over closed active (unpaused) segments
  double active_sim_s_ = 0.0;
  clock::time_point segment_wall_start_{};
  time_ns segment_sim_start_ = 0;
  time_ns last_sim_ = 0;
  // Rolling window of (wall, sim) samples; `oldest_` is the oldest sample within ~1 s of the newest.
  static constexpr std::size_t window_size = 256;
  std::array<std::pair<clock::time_point, time_ns>, window_size> window_{};
  std::size_t window_next_ = 0;
  std::size_t window_count_ = 0;
  std::size_t window_span_ = 0;  // samples from the oldest used to the newest, inclusive
  std::size_t lateness_next_ = 0;
  double spin_s_ = 0.0;

  // Published by the pacing thread for readers (relaxed: each figure on its own).
  std::atomic<double> published_factor_{0.0};
  std::atomic<double> published_total_{0.0};
  std::atomic<double> published_rolling_{0.0};
  std::atomic<double> published_max_{0.0};
  std::atomic<double> published_spin_{0.0};
  std::atomic<std::int64_t> overruns_{0};
  std::atomic<std::int64_t> paced_steps_{0};
  std::atomic<std::size_t> lateness_count_{0};
  std::array<std::atomic<float>, lateness_window> lateness_{};
};

}  // namespace marops
