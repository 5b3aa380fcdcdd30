#pragma once
// PowerPlant: diesel-electric gensets on one common bus (Sorensen 2011, ch. 9; Kundur 1994, ch. 11 and 9).
//
// genset_count identical gensets of rating S (W) each; genset k is online unless genset_trip[k] is set (a trip is
// latched). With P_m,k the mechanical power of online genset k and P_load the electrical load on the bus:
//   swing:      (sum_online 2 H S) df/dt / f0 = sum_online P_m,k - P_load
//   droop:      P_ref,k = S (p_set + (f0 - f) / (R f0)),  clipped to [0, S]
//   governor:   dP_m,k/dt = clamp((P_ref,k - P_m,k) / T_g, -r S, +r S)              (r: rate limit in pu/s)
//   secondary:  dp_set/dt = (f0 - f) / (f0 R T_s)   (slow isochronous restore; T_s = 0 switches it off)
// P_load = sum drive_power[i] + hotel_load + crane_load. Integrated with fixed-step RK4 (sub-steps <= 10 ms).
// Available power for the thrusters: P_avail = max_load_fraction * S * online - hotel_load - crane_load (>= 0).
// Power limitation (thrust ~ P^(2/3) for a propeller): with D = sum drive_power_demand[i],
//   power_limit_factor = min(1, (P_avail / D)^(2/3)) * frequency taper,
// where the taper falls linearly from 1 at load_shed_frequency to 0 at underfrequency_trip (fast load reduction).
// Blackout (latched): every genset offline, or f below underfrequency_trip; then the bus is dead (f = 0, factor 0).
// Outputs P1..P6 (genset k's electrical power, W), Ptot, bus_frequency (Hz), available_power (W), power_limit_factor,
// online_count, blackout.
#include <array>

#include "marops/core/native_component.hpp"

namespace marops::models {

class PowerPlant : public NativeComponent {
 public:
  static constexpr int max_gensets = 6;
  static constexpr int max_drives = 4;
  PowerPlant();

 protected:
  void on_initialize() override;
  void on_step(time_ns t, time_ns dt) override;

 private:
  // State: [0] frequency (Hz), [1] p_set (pu), [2 + k] P_m,k (W).
  static constexpr int state_size = 2 + max_gensets;
  using State = std::array<double, state_size>;
  void derivatives(const State& x, double load_w, State& dx) const;
  void update_outputs();

  // Parameters: each one's name, default, unit and range stand in its declaration row in power_plant.cpp.
  std::int64_t genset_count_;
  double genset_rating_w_;
  double inertia_constant_s_;
  double nominal_frequency_hz_;
  double droop_;
  double governor_time_constant_s_;
  double governor_rate_limit_pu_s_;
  double secondary_time_constant_s_;
  double max_load_fraction_;
  double load_shed_frequency_hz_;
  double underfrequency_trip_hz_;

  std::array<double, max_drives> drive_power_w_{};
  std::array<double, max_drives> drive_power_demand_w_{};
  double hotel_load_w_ = 80e3;
  double crane_load_w_ = 0.0;
  std::array<bool, max_gensets> trip_{};

  std::array<double, max_gensets> genset_power_w_{};
  double total_power_w_ = 0.0;
  double bus_frequency_hz_ = 60.0;
  double available_power_w_ = 0.0;
  double power_limit_factor_ = 1.0;
  double online_count_ = 0.0;
  bool blackout_ = false;

  State x_{};
  std::array<bool, max_gensets> online_{};
};

}  // namespace marops::models
