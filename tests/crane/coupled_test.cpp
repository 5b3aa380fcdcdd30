// The crane coupled with the VesselModel: the system is gunnerus_crane.json reduced to the vessel, the crane and (for
// the compensation tests) the controllers, with every connection among them kept as in the scenario. Calm water for
// statics against hydrostatics, regular waves for compensation; the full scenario for the done-when run.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "crane_harness.hpp"
#include "marops/config/scenario.hpp"
#include "marops/core/math/constants.hpp"
#include "marops/models/register.hpp"

using crane_test::value;

namespace {

using marops::math::pi;
const std::string scenario_path = std::string(MAROPS_SOURCE_DIR) + "/scenarios/gunnerus_crane.json";

nlohmann::json read_scenario() {
  // gunnerus_crane.json extends gunnerus_dp.json: read it with the extension resolved.
  return marops::read_scenario_document(scenario_path, marops::models::builtin_registry());
}

std::string instance_of(const std::string& full) { return full.substr(0, full.find('.')); }

// gunnerus_crane.json with only the given instances (and the connections among them), DP events dropped, and
// per-instance parameter overrides.
marops::Scenario reduced(const std::set<std::string>& keep, const nlohmann::json& overrides) {
  nlohmann::json doc = read_scenario();
  nlohmann::json components = nlohmann::json::array();
  for (auto c : doc["components"]) {
    const std::string name = c["name"];
    if (!keep.count(name)) continue;
    if (overrides.contains(name)) {
      for (const auto& [k, v] : overrides[name].items()) c["parameters"][k] = v;
    }
    components.push_back(c);
  }
  nlohmann::json connections = nlohmann::json::array();
  for (const auto& c : doc["connections"]) {
    if (keep.count(instance_of(c["from"])) && keep.count(instance_of(c["to"]))) connections.push_back(c);
  }
  doc["components"] = components;
  doc["connections"] = connections;
  doc["events"] = nlohmann::json::array();
  // The sections that name variables refer to instances this reduction may drop.
  doc.erase("recording");
  doc.erase("operator_inputs");
  doc.erase("environment");
  doc.erase("alarms");
  return marops::load_scenario_json(doc, scenario_path, marops::models::builtin_registry());
}

const nlohmann::json calm = {{"wave_spectrum", 0}, {"wave_height", 0.0}, {"global_cur_vel", 0.0},
                             {"input_global_wind_vel", 0.0}};

// Hydrostatic heel of the ship's linear restoring (as in the VesselModel: vertical loads in the level frame):
// phi = sum F_down,i (y_i - y_cg) / (rho g V GM_T). The crane's forces and points are its outputs; the fixed-base tests
// check those against an independent centre of gravity.
double predicted_heel(marops::Execution& e) {
  const double rho = 1025.0, g = 9.81, volume = 560.12, gm = 2.304;
  const double y_cg = value(e, "vesselModel.cg_y_rel_cl");
  const double moment = value(e, "crane.craneForce[3]") * (value(e, "crane.cranePosition[2]") - y_cg) +
                        value(e, "crane.loadForce[3]") * (value(e, "crane.tipPositionShipFrame[2]") - y_cg);
  return moment / (rho * g * volume * gm);
}

// Mean roll over the last `window` seconds of a run to `until`.
double mean_roll(marops::Execution& e, double until, double window) {
  double sum = 0.0;
  int n = 0;
  while (marops::to_seconds(e.time()) < until - 1e-9) {
    e.step();
    if (marops::to_seconds(e.time()) > until - window) {
      sum += value(e, "vesselModel.cgShipMotion.angularDisplacement.roll");
      ++n;
    }
  }
  return sum / n;
}

}  // namespace

TEST(CraneVesselCoupled, StaticHeelMatchesHydrostaticsAndSlewingToTheOtherSideMovesIt) {
  const nlohmann::json overrides = {
      {"vesselModel", calm},
      {"crane", {{"input_cl1_init", 1.5}, {"input_cl2_init", 1.7}, {"input_cl3_init", 8.0}, {"payload_damping", 400.0}}}};
  auto s = reduced({"vesselModel", "crane"}, overrides);
  auto& e = *s.execution;
  e.initialize();
  // Roll decays with zeta ~0.05 at 1.34 rad/s (time constant ~15 s): 150 s leaves e^-10 of the start transient.
  const double heel_starboard = mean_roll(e, 150.0, 10.0);
  const double predicted_starboard = predicted_heel(e);
  ASSERT_GT(predicted_starboard, 0.005);  // boom out to starboard: starboard down, positive roll
  // 5 % (the figure); the linear hydrostatics of the model make the agreement much closer.
  EXPECT_NEAR(heel_starboard, predicted_starboard, 0.05 * predicted_starboard);

  // Slew the loaded boom to port (pi at 0.1 rad/s) and let it settle.
  const double slew_start = value(e, "crane.slewAngle");
  e.set_value(e.system().resolve("crane.craneSetPoint1[1]"), 0.1);
  while (value(e, "crane.slewAngle") < slew_start + pi - 0.1 * 0.2) e.step();  // stop so the lag lands it at +pi
  e.set_value(e.system().resolve("crane.craneSetPoint1[1]"), 0.0);
  const double heel_port = mean_roll(e, marops::to_seconds(e.time()) + 150.0, 10.0);
  const double predicted_port = predicted_heel(e);
  EXPECT_NEAR(value(e, "crane.slewAngle") - slew_start, pi, 0.01);
  ASSERT_LT(predicted_port, predicted_starboard);
  const double moved = heel_port - heel_starboard, predicted_moved = predicted_port - predicted_starboard;
  EXPECT_NEAR(moved, predicted_moved, 0.05 * std::fabs(predicted_moved));
  EXPECT_FALSE(e.failed());
}

namespace {

struct WaveMotion {
  double tip_amplitude_m, payload_heave_amplitude_m;  // amplitudes at the wave frequency (m)
};

// Amplitude of the motion at the wave frequency (single-bin Fourier projection over a whole number of wave periods):
// what the compensation must cancel, free of the slow drift of the undamped (no DP) hull that the tip compensation's
// washout leaves alone by design.
constexpr double wave_period_s = 8.0;
// A least-squares straight line is removed first: a ramp would leak range / (pi k) into the k-th bin.
double amplitude_at_wave_frequency(const std::vector<double>& x, double dt_s) {
  const double n = double(x.size());
  double st = 0.0, sx = 0.0, stt = 0.0, stx = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double t = double(i);
    st += t;
    sx += x[i];
    stt += t * t;
    stx += t * x[i];
  }
  const double slope = (n * stx - st * sx) / (n * stt - st * st);
  const double intercept = (sx - slope * st) / n;
  const double w = 2.0 * pi / wave_period_s;
  double c = 0.0, s = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double e = x[i] - (intercept + slope * double(i));
    c += e * std::cos(w * dt_s * double(i));
    s += e * std::sin(w * dt_s * double(i));
  }
  return 2.0 * std::hypot(c, s) / n;
}

WaveMotion run_in_waves(bool tip_on, bool ahc_on) {
  const nlohmann::json overrides = {
      {"vesselModel",
       {{"wave_spectrum", 3}, {"wave_height", 1.0}, {"peak_period", wave_period_s}, {"wave_direction", 2.356194490192345},
        {"wave_drift_scale", 0.0}, {"global_cur_vel", 0.0}, {"input_global_wind_vel", 0.0}, {"environment_ramp_time", 10.0}}},
      {"crane", {{"input_theta1_init", -1.2}, {"input_cl1_init", 1.5}, {"input_cl2_init", 1.6}, {"input_cl3_init", 5.0},
                 {"wire_initial_length", 6.0}}}};
  auto s = reduced({"vesselModel", "crane", "tipSetPoint", "tipController", "ahcController"}, overrides);
  auto& e = *s.execution;
  e.set_value(e.system().resolve("tipSetPoint.cmd"), tip_on ? 1.0 : 0.0);
  e.set_value(e.system().resolve("ahcController.cmd"), ahc_on ? 1.0 : 0.0);
  e.initialize();
  std::vector<double> tip[3], heave;
  while (marops::to_seconds(e.time()) < 120.0) {
    e.step();
    if (marops::to_seconds(e.time()) > 40.0 + 1e-9) {  // 40..120 s: ten wave periods
      for (int k = 0; k < 3; ++k) tip[k].push_back(value(e, "crane.tipPosition[" + std::to_string(k + 1) + "]"));
      heave.push_back(value(e, "crane.loadPosition[3]"));
    }
  }
  EXPECT_FALSE(e.failed());
  double tip_amp[3];
  for (int k = 0; k < 3; ++k) tip_amp[k] = amplitude_at_wave_frequency(tip[k], 0.01);
  return {std::sqrt(tip_amp[0] * tip_amp[0] + tip_amp[1] * tip_amp[1] +
                    tip_amp[2] * tip_amp[2]),
          amplitude_at_wave_frequency(heave, 0.01)};
}

}  // namespace

TEST(CraneVesselCoupled, InRegularWavesHeaveCompensationCancelsMostOfThePayloadHeave) {
  const WaveMotion off = run_in_waves(false, false), on = run_in_waves(false, true);
  ASSERT_GT(off.payload_heave_amplitude_m, 0.05);
  // The issue asks for at least 80 % less payload heave.
  EXPECT_LT(on.payload_heave_amplitude_m, 0.2 * off.payload_heave_amplitude_m)
      << "off " << off.payload_heave_amplitude_m << " on " << on.payload_heave_amplitude_m;
}

TEST(CraneVesselCoupled, InRegularWavesTipCompensationCancelsMostOfTheTipMotion) {
  const WaveMotion off = run_in_waves(false, false), on = run_in_waves(true, false);
  ASSERT_GT(off.tip_amplitude_m, 0.05);
  // The issue asks for at least 70 % less NED tip motion.
  EXPECT_LT(on.tip_amplitude_m, 0.3 * off.tip_amplitude_m) << "off " << off.tip_amplitude_m << " on " << on.tip_amplitude_m;
}

TEST(CraneVesselCoupled, DoneWhenSlewingThirtyDegreesPerMinuteRollsTheVessel) {
  // The run: marops run scenarios/gunnerus_crane.json --duration 400 --set crane.craneSetPoint1[1]=0.0087
  marops::ScenarioOverrides o;
  o.duration_s = 400.0;
  o.sets.emplace_back("crane.craneSetPoint1[1]", "0.0087");
  auto s = marops::load_scenario(scenario_path, marops::models::builtin_registry(), o);
  auto& e = *s.execution;
  e.initialize();
  const double start = value(e, "crane.slewAngle");
  std::vector<double> roll, predicted;
  double at_60 = 0.0;
  while (e.time() < s.duration) {
    e.step();
    const double t = marops::to_seconds(e.time());
    if (std::fabs(t - 60.0) < 1e-9) at_60 = value(e, "crane.slewAngle") - start;
    roll.push_back(value(e, "vesselModel.cgShipMotion.angularDisplacement.roll"));
    predicted.push_back(predicted_heel(e));
  }
  ASSERT_FALSE(e.failed()) << e.failure_message();
  // 0.0087 rad/s = 29.9 deg per minute, less the 0.2 s lag of the slew drive.
  EXPECT_NEAR(at_60 * 180.0 / pi, 0.0087 * (60.0 - 0.2) * 180.0 / pi, 0.01);
  EXPECT_NEAR((value(e, "crane.slewAngle") - start) * 180.0 / pi, 0.0087 * (400.0 - 0.2) * 180.0 / pi, 0.05);
  // The roll follows the slewing crane's moment: 30 s means of roll and of the hydrostatic prediction agree to
  // 25 % of the prediction's swing (the sea state of the scenario adds wave roll and the dynamic response lags).
  const std::size_t window = 3000;
  double lo = 1e9, hi = -1e9, worst = 0.0;
  for (std::size_t i = 6000; i + window <= roll.size(); i += window) {
    double r = 0.0, p = 0.0;
    for (std::size_t k = i; k < i + window; ++k) {
      r += roll[k];
      p += predicted[k];
    }
    r /= window;
    p /= window;
    lo = std::min(lo, p);
    hi = std::max(hi, p);
    worst = std::max(worst, std::fabs(r - p));
  }
  ASSERT_GT(hi - lo, 0.002);  // the slew moves the crane's moment enough to see
  EXPECT_LT(worst, 0.25 * (hi - lo)) << "swing " << hi - lo;
}
