#include "marops/models/power/power_plant.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace marops::models {

PowerPlant::PowerPlant()
    : NativeComponent("PowerPlant", "gensets on a common bus: swing equation, droop governors, power limitation") {
  parameter("genset_count", &genset_count_, 2, "number of gensets (1..6)").range(1, max_gensets);
  parameter("genset_rating", &genset_rating_w_, 475e3, "W", "rated power of each genset").min(1.0);
  parameter("inertia_constant", &inertia_constant_s_, 1.5, "s", "H of each genset (on its rating)").min(1e-3);
  parameter("nominal_frequency", &nominal_frequency_hz_, 60.0, "Hz", "bus frequency f0").min(1.0);
  parameter("droop", &droop_, 0.04, "", "governor droop R (pu frequency per pu power)").range(1e-3, 0.5);
  parameter("governor_time_constant", &governor_time_constant_s_, 1.0, "s", "engine + governor lag T_g").min(1e-3);
  parameter("governor_rate_limit", &governor_rate_limit_pu_s_, 0.5, "1/s", "max dP_m/dt in pu/s").min(1e-6);
  parameter("secondary_time_constant", &secondary_time_constant_s_, 20.0, "s", "frequency restore T_s (0: off)").min(0.0);
  parameter("max_load_fraction", &max_load_fraction_, 0.95, "", "usable fraction of the online rating").range(0.1, 1.0);
  parameter("load_shed_frequency", &load_shed_frequency_hz_, 58.0, "Hz", "frequency where thrust reduction starts").min(0.0);
  parameter("underfrequency_trip", &underfrequency_trip_hz_, 54.0, "Hz", "blackout below this frequency").min(0.0);

  real_array("drive_power", drive_power_w_.data(), max_drives, Causality::input, "W", "electrical power of drive i");
  real_array("drive_power_demand", drive_power_demand_w_.data(), max_drives, Causality::input, "W", "power demanded by drive i");
  real("hotel_load", &hotel_load_w_, Causality::input, "W", "hotel load (at most what the largest plant could supply)")
      .min(0.0)
      .max_from("genset_rating", max_gensets);
  real("crane_load", &crane_load_w_, Causality::input, "W", "crane hydraulic power pack load")
      .min(0.0)
      .max_from("genset_rating", max_gensets);
  for (int k = 0; k < max_gensets; ++k) {
    boolean("genset_trip[" + std::to_string(k + 1) + "]", &trip_[static_cast<std::size_t>(k)], Causality::input,
            "true trips genset k (latched)");
  }

  for (int k = 0; k < max_gensets; ++k) {
    real("P" + std::to_string(k + 1), &genset_power_w_[static_cast<std::size_t>(k)], Causality::output, "W",
         "electrical power of genset k");
  }
  real("Ptot", &total_power_w_, Causality::output, "W", "total generated power");
  real("bus_frequency", &bus_frequency_hz_, Causality::output, "Hz", "common-bus frequency");
  real("available_power", &available_power_w_, Causality::output, "W", "power available for the thrusters")
      .depends_on({"hotel_load", "crane_load"});
  real("power_limit_factor", &power_limit_factor_, Causality::output, "", "thrust factor for the drives")
      .depends_on({"drive_power_demand[1]", "drive_power_demand[2]", "drive_power_demand[3]", "drive_power_demand[4]",
                   "hotel_load", "crane_load"});
  real("online_count", &online_count_, Causality::output, "", "gensets online");
  boolean("blackout", &blackout_, Causality::output, "true after a blackout (latched)");

  state("x", x_.data(), x_.size());
  state("online", online_.data(), online_.size());
}

void PowerPlant::on_initialize() {
  if (underfrequency_trip_hz_ >= load_shed_frequency_hz_) {
    fail_parameter("underfrequency_trip", "must be below load_shed_frequency");
  }
  if (load_shed_frequency_hz_ >= nominal_frequency_hz_) {
    fail_parameter("load_shed_frequency", "must be below nominal_frequency");
  }
  const int n = static_cast<int>(genset_count_);
  online_.fill(false);
  for (int k = 0; k < n; ++k) online_[static_cast<std::size_t>(k)] = !trip_[static_cast<std::size_t>(k)];
  blackout_ = false;
  // Start in equilibrium at f0 with the initial load shared equally.
  double load = hotel_load_w_ + crane_load_w_;
  for (double p : drive_power_w_) load += p;
  int online = 0;
  for (bool o : online_) online += o ? 1 : 0;
  x_.fill(0.0);
  x_[0] = nominal_frequency_hz_;
  if (online == 0) {
    blackout_ = true;
  } else {
    const double share = load / online;
    x_[1] = share / genset_rating_w_;
    for (int k = 0; k < n; ++k) {
      if (online_[static_cast<std::size_t>(k)]) x_[2 + static_cast<std::size_t>(k)] = std::min(share, genset_rating_w_);
    }
  }
  update_outputs();
}

void PowerPlant::derivatives(const State& x, double load_w, State& dx) const {
  dx.fill(0.0);
  const double f0 = nominal_frequency_hz_;
  const double s = genset_rating_w_;
  double inertia = 0.0, mechanical = 0.0;
  for (int k = 0; k < max_gensets; ++k) {
    const auto i = static_cast<std::size_t>(k);
    if (!online_[i]) continue;
    const double p_ref = std::clamp(s * (x[1] + (f0 - x[0]) / (droop_ * f0)), 0.0, s);
    dx[2 + i] = std::clamp((p_ref - x[2 + i]) / governor_time_constant_s_, -governor_rate_limit_pu_s_ * s,
                           governor_rate_limit_pu_s_ * s);
    inertia += 2.0 * inertia_constant_s_ * s;
    mechanical += x[2 + i];
  }
  dx[0] = f0 * (mechanical - load_w) / inertia;
  if (secondary_time_constant_s_ > 0.0) dx[1] = (f0 - x[0]) / (f0 * droop_ * secondary_time_constant_s_);
}

void PowerPlant::on_step(time_ns, time_ns dt) {
  // Trips are latched.
  for (int k = 0; k < max_gensets; ++k) {
    const auto i = static_cast<std::size_t>(k);
    if (trip_[i] && online_[i]) {
      online_[i] = false;
      x_[2 + i] = 0.0;
    }
  }
  int online = 0;
  for (bool o : online_) online += o ? 1 : 0;
  if (online == 0) blackout_ = true;

  if (!blackout_) {
    double load = hotel_load_w_ + crane_load_w_;
    for (double p : drive_power_w_) load += std::max(0.0, p);
    // Fixed-step RK4 with sub-steps of at most 10 ms (the fastest time constant is T_g ~ 1 s).
    const double h_total = to_seconds(dt);
    const int substeps = std::max(1, static_cast<int>(std::ceil(h_total / 0.01 - 1e-9)));
    const double h = h_total / substeps;
    State k1, k2, k3, k4, tmp;
    for (int sstep = 0; sstep < substeps; ++sstep) {
      derivatives(x_, load, k1);
      for (int i = 0; i < state_size; ++i) tmp[i] = x_[i] + 0.5 * h * k1[i];
      derivatives(tmp, load, k2);
      for (int i = 0; i < state_size; ++i) tmp[i] = x_[i] + 0.5 * h * k2[i];
      derivatives(tmp, load, k3);
      for (int i = 0; i < state_size; ++i) tmp[i] = x_[i] + h * k3[i];
      derivatives(tmp, load, k4);
      for (int i = 0; i < state_size; ++i) x_[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    }
    if (x_[0] < underfrequency_trip_hz_) blackout_ = true;
  }
  update_outputs();
}

void PowerPlant::update_outputs() {
  int online = 0;
  for (bool o : online_) online += o ? 1 : 0;
  online_count_ = online;
  total_power_w_ = 0.0;
  if (blackout_) {
    genset_power_w_.fill(0.0);
    bus_frequency_hz_ = 0.0;
    available_power_w_ = 0.0;
    power_limit_factor_ = 0.0;
    return;
  }
  for (int k = 0; k < max_gensets; ++k) {
    const auto i = static_cast<std::size_t>(k);
    genset_power_w_[i] = online_[i] ? x_[2 + i] : 0.0;
    total_power_w_ += genset_power_w_[i];
  }
  bus_frequency_hz_ = x_[0];
  available_power_w_ = std::max(0.0, max_load_fraction_ * genset_rating_w_ * online - hotel_load_w_ - crane_load_w_);
  double demand = 0.0;
  for (double p : drive_power_demand_w_) demand += std::max(0.0, p);
  double factor = 1.0;
  if (demand > available_power_w_) factor = std::cbrt(std::pow(available_power_w_ / demand, 2.0));
  const double taper = std::clamp((x_[0] - underfrequency_trip_hz_) / (load_shed_frequency_hz_ - underfrequency_trip_hz_), 0.0, 1.0);
  power_limit_factor_ = factor * taper;
}

}  // namespace marops::models
