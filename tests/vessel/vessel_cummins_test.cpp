// The vessel model with a hydrodynamic database (Cummins' equation, docs/models/vessel.md "Verification"): regular-
// wave RAOs from time-domain runs against the frequency-domain RAOs of the same database, long-wave limits, decay
// periods against the frequency-domain natural periods, the fluid memory's stability and passivity.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <complex>
#include <cstdio>
#include <filesystem>
#include <vector>

#include "marops/models/seakeeping/hydro_database_io.hpp"
#include "marops/models/seakeeping/motion_rao.hpp"
#include "marops/models/seakeeping/radiation_fit.hpp"
#include "vessel_harness.hpp"

using namespace vessel_test;
namespace sk = marops::models::seakeeping;

namespace {

const char* const scenario_dir = MAROPS_SOURCE_DIR "/scenarios";
const char* const database_file = "data/gunnerus_hydro.txt";
enum { kSurge, kSway, kHeave, kRoll, kPitch, kYaw };

bool database_present() { return std::filesystem::exists(std::string(scenario_dir) + "/" + database_file); }

// The default Gunnerus with the database, as scenarios/parameters/gunnerus_vessel.json sets it: no extra linear
// heave and pitch damping (radiation damps them). The manoeuvring drag (quadratic surge, sway, yaw) and the mean
// drift are switched off for the RAO comparison: the frequency-domain model is linear and has neither.
void configure(Harness& h, bool linear) {
  h.set_text("hydro_database", database_file);
  h.set("damping_ratio_heave", 0.0);
  h.set("damping_ratio_pitch", 0.0);
  if (linear) {
    h.set("quadratic_damping_surge", 0.0);
    h.set("quadratic_damping_sway", 0.0);
    h.set("quadratic_damping_yaw", 0.0);
    h.set("wave_drift_scale", 0.0);
  }
}

// Linear interpolation of the database in frequency; the excitation in heading by the periodic cubic Hermite with
// Catmull-Rom tangents, in the real and imaginary parts, as the model's tables do (written out here again).
struct FrequencyPoint {
  sk::Matrix6d a, b;
  sk::Vector6cd x;
};
FrequencyPoint at_frequency(const sk::HydroDatabase& db, double w, double beta) {
  const auto& f = db.frequencies_rad_s;
  std::size_t i = 0;
  while (i + 2 < f.size() && f[i + 1] < w) ++i;
  const double s = std::clamp((w - f[i]) / (f[i + 1] - f[i]), 0.0, 1.0);
  const auto& h = db.headings_rad;
  const int n = static_cast<int>(h.size());
  const double b = std::fmod(std::fmod(beta, 2 * pi) + 2 * pi, 2 * pi);
  int j = -1;  // the node at or below b; -1 wraps to the last heading minus 2 pi
  for (int k = 0; k < n; ++k)
    if (h[static_cast<std::size_t>(k)] <= b) j = k;
  // Node k (any integer): heading h[k mod n] plus 2 pi per wrap.
  const auto node = [&](int k) { return static_cast<std::size_t>(((k % n) + n) % n); };
  const auto angle = [&](int k) { return h[node(k)] + 2 * pi * std::floor(static_cast<double>(k) / n); };
  FrequencyPoint p;
  p.a = (1 - s) * db.added_mass[i] + s * db.added_mass[i + 1];
  p.b = (1 - s) * db.damping[i] + s * db.damping[i + 1];
  auto x_at = [&](int k) {
    return ((1 - s) * db.excitation[db.at(node(k), i)] + s * db.excitation[db.at(node(k), i + 1)]).eval();
  };
  const double span = angle(j + 1) - angle(j), u = (b - angle(j)) / span;
  const sk::Vector6cd m0 = (x_at(j + 1) - x_at(j - 1)) / (angle(j + 1) - angle(j - 1));
  const sk::Vector6cd m1 = (x_at(j + 2) - x_at(j)) / (angle(j + 2) - angle(j));
  const double u2 = u * u, u3 = u2 * u;
  p.x = (2 * u3 - 3 * u2 + 1) * x_at(j) + (u3 - 2 * u2 + u) * span * m0 + (3 * u2 - 2 * u3) * x_at(j + 1) +
        (u3 - u2) * span * m1;
  return p;
}

// Frequency-domain RAO with the quadratic roll damping linearised at the roll amplitude (fixed-point iteration).
sk::Vector6cd frequency_domain_rao(const marops::models::VesselModel& m, double w, double beta, double wave_amp) {
  const auto& db = m.hydro_database();
  const FrequencyPoint p = at_frequency(db, w, beta);
  double roll_amp = 0.0;
  sk::Vector6cd x;
  for (int it = 0; it < 50; ++it) {
    x = sk::solve_motion(w, m.rigid_body_mass(), p.a, p.b + m.viscous_damping(w, roll_amp), db.restoring, p.x);
    const double next = std::abs(x[kRoll]) * wave_amp;
    if (std::fabs(next - roll_amp) < 1e-9) break;
    roll_amp = next;
  }
  return x;
}

// Amplitude of the harmonic at w of a signal by least squares on (1, cos, sin) over the samples.
double harmonic_amplitude(const std::vector<double>& t, const std::vector<double>& x, double w) {
  Eigen::MatrixXd a(static_cast<Eigen::Index>(t.size()), 3);
  Eigen::VectorXd y(static_cast<Eigen::Index>(t.size()));
  for (std::size_t i = 0; i < t.size(); ++i) {
    const auto r = static_cast<Eigen::Index>(i);
    a(r, 0) = 1.0;
    a(r, 1) = std::cos(w * t[i]);
    a(r, 2) = std::sin(w * t[i]);
    y(r) = x[i];
  }
  const Eigen::Vector3d c = a.colPivHouseholderQr().solve(y);
  return std::hypot(c(1), c(2));
}

// Time-domain response amplitudes per metre of wave amplitude: heave, roll, pitch. Regular wave of amplitude
// wave_amp with relative heading beta (propagation relative to the bow): the ship heads north, so the waves come
// from beta + pi. The environment ramps in over 10 s; the responses settle
// for `settle` s (more than 6 decay time constants of the least damped mode, roll: 1 / (zeta w) about 15 s), then
// `periods` whole periods are fitted.
struct TimeDomainRao {
  double heave = 0, roll = 0, pitch = 0;
  double mean_yaw = 0;  // the heading drifts slowly (no yaw restoring; the Munk moment has a mean): rad
};
TimeDomainRao time_domain_rao(double period, double beta, double wave_amp, double settle, int periods,
                              double quadratic_roll = 0.0) {
  Harness h(1, scenario_dir);
  configure(h, true);
  if (quadratic_roll > 0.0) h.set("quadratic_damping_roll", quadratic_roll);
  h.set("wave_spectrum", 3);
  h.set("wave_height", 2.0 * wave_amp);
  h.set("peak_period", period);
  h.set("wave_direction", std::fmod(beta + pi, 2 * pi));
  h.initialize();
  const double dt = 0.05;
  h.run(10.0 + settle, dt);
  std::vector<double> t, z, phi, theta;
  double yaw = 0.0;
  h.run(periods * period, dt, [&](double tt) {
    yaw += h.get("cgShipMotion.angularDisplacement.yaw");
    t.push_back(tt);
    z.push_back(h.get("cgShipMotion.ned.down"));
    phi.push_back(h.get("cgShipMotion.angularDisplacement.roll"));
    theta.push_back(h.get("cgShipMotion.angularDisplacement.pitch"));
  });
  const double w = 2 * pi / period;
  return {harmonic_amplitude(t, z, w) / wave_amp, harmonic_amplitude(t, phi, w) / wave_amp,
          harmonic_amplitude(t, theta, w) / wave_amp, yaw / static_cast<double>(t.size())};
}

#define REQUIRE_DATABASE()                                                                                  \
  if (!database_present()) GTEST_FAIL() << "scenarios/" << database_file << " is missing (the default Gunnerus " \
                                                                            "database)"

}  // namespace

TEST(VesselCummins, RefusesAForwardSpeedDatabase) {
  // Cummins' equation and its fluid-memory fit are the zero-speed ones (docs/models/vessel.md, "Forward speed"): a
  // database computed at speed is an error naming the parameter and the speed, not silently used.
  REQUIRE_DATABASE();
  sk::HydroDatabase db = sk::read_hydro_database(std::string(scenario_dir) + "/" + database_file);
  db.forward_speed_m_s = 2.5;
  const std::string path = ::testing::TempDir() + "/marops_speed_database.txt";
  sk::write_hydro_database(db, path);
  Harness h(1, scenario_dir);
  configure(h, false);
  h.set_text("hydro_database", path);
  std::string message;
  try {
    h.initialize();
  } catch (const std::exception& e) {
    message = e.what();
  }
  EXPECT_NE(message.find("hydro_database"), std::string::npos) << message;
  EXPECT_NE(message.find("forward speed of 2.5"), std::string::npos) << message;
  std::remove(path.c_str());
}

TEST(VesselCummins, UsesTheDatabaseAboutTheCg) {
  REQUIRE_DATABASE();
  Harness h(1, scenario_dir);
  configure(h, false);
  h.initialize();
  const auto& m = *h.model;
  ASSERT_TRUE(m.uses_hydro_database());
  // The database is about the CG: C35 there is -rho g A_wp (x_F - x_G) (pitch bow up, z down), C44 = rho g V GM_T.
  const auto& c = m.hydro_database().restoring;
  EXPECT_NEAR(c(2, 4), c(4, 2), 1e-9 * std::fabs(c(2, 2)));
  EXPECT_GT(c(3, 3), 0.0);
  EXPECT_GT(c(4, 4), 0.0);
  // The state grew by the fluid memory's states; old rigid-body state first.
  EXPECT_GT(m.fluid_memory().state_count(), 0);
  std::printf("fluid memory: %zu kernels, %d states\n", m.fluid_memory().kernels.size(),
              m.fluid_memory().state_count());
  for (const auto& k : m.fluid_memory().kernels) {
    std::printf("  %s-%s order %d fit error %.4f\n", sk::dof_name(k.row), sk::dof_name(k.col), k.model.order(),
                k.fit_error);
  }
}

TEST(VesselCummins, FluidMemoryIsStableAndPassive) {
  REQUIRE_DATABASE();
  Harness h(1, scenario_dir);
  configure(h, false);
  h.initialize();
  const auto& memory = h.model->fluid_memory();
  const auto& db = h.model->hydro_database();
  double b_max = 0.0;
  for (const auto& b : db.damping) b_max = std::max(b_max, b.diagonal().cwiseAbs().maxCoeff());
  for (const auto& k : memory.kernels) {
    // Stable: every pole in the open left half-plane.
    const Eigen::VectorXcd poles = k.model.a.eigenvalues();
    for (Eigen::Index i = 0; i < poles.size(); ++i) EXPECT_LT(poles(i).real(), 0.0) << k.row << k.col;
    // The fit error the identification reports (relative RMS of K(i w)); 5 % bounds what the RAO comparison can
    // tolerate (the memory is part of the 3 % budget).
    EXPECT_LT(k.fit_error, 0.05) << sk::dof_name(k.row) << "-" << sk::dof_name(k.col);
  }
  // Passive as a whole: the Hermitian part of the 6x6 K(i w) is positive semi-definite on a dense grid (energy only
  // leaves the hull through radiation), to round-off relative to the largest damping.
  for (int n = 0; n <= 400; ++n) {
    const double w = 0.02 * std::pow(10.0, 3.0 * n / 400.0);
    Eigen::Matrix<std::complex<double>, 6, 6> k = Eigen::Matrix<std::complex<double>, 6, 6>::Zero();
    for (const auto& kernel : memory.kernels) k(kernel.row, kernel.col) += kernel.model.response(w);
    const Eigen::Matrix<std::complex<double>, 6, 6> herm = 0.5 * (k + k.adjoint());
    const double min_eig = Eigen::SelfAdjointEigenSolver<Eigen::Matrix<std::complex<double>, 6, 6>>(herm)
                               .eigenvalues()
                               .minCoeff();
    EXPECT_GT(min_eig, -1e-3 * b_max) << "w = " << w;
  }
}

TEST(VesselCummins, RegularWaveRaosMatchTheFrequencyDomain) {
  REQUIRE_DATABASE();
  Harness ref(1, scenario_dir);
  configure(ref, true);
  ref.initialize();
  const double wave_amp = 0.1;  // small: the kinematic and Coriolis nonlinearities stay below 0.1 %
  int compared = 0;
  double worst = 0.0;
  for (double period : {4.0, 6.0, 8.0, 10.0, 12.0}) {
    const double w = 2 * pi / period, k = w * w / 9.81;
    for (double deg : {0.0, 45.0, 90.0, 135.0, 180.0}) {
      const double beta = deg * pi / 180.0;
      const TimeDomainRao td = time_domain_rao(period, beta, wave_amp, 100.0, period < 7.0 ? 8 : 4);
      // At the relative heading the ship had over the fit (the mean yaw is below 0.05 rad).
      const sk::Vector6cd fd = frequency_domain_rao(*ref.model, w, beta - td.mean_yaw, wave_amp);
      EXPECT_LT(std::fabs(td.mean_yaw), 0.05);
      // Non-negligible: at least 5 % of the response's natural scale (heave 1 m/m, roll and pitch the wave slope
      // k rad/m). Below that the response sits in a cancellation of terms (or is zero by symmetry: roll in head and
      // following seas), where both models' small absolute errors (linear interpolation of the excitation between
      // the database's frequencies, the 2 % fit error of the memory) make a relative tolerance meaningless; there
      // the difference must stay below 1 % of the scale instead.
      const double scale[3] = {1.0, k, k};
      const double fdv[3] = {std::abs(fd[kHeave]), std::abs(fd[kRoll]), std::abs(fd[kPitch])};
      const double tdv[3] = {td.heave, td.roll, td.pitch};
      const char* names[3] = {"heave", "roll", "pitch"};
      for (int d = 0; d < 3; ++d) {
        if (fdv[d] >= 0.05 * scale[d]) {
          const double rel = tdv[d] / fdv[d] - 1.0;
          worst = std::max(worst, std::fabs(rel));
          ++compared;
          std::printf("T %4.1f s beta %5.1f deg %-5s FD %.4f TD %.4f (%+.2f %%) mean yaw %.4f rad\n", period, deg,
                      names[d], fdv[d], tdv[d], 100 * rel, td.mean_yaw);
          EXPECT_NEAR(rel, 0.0, 0.03) << names[d] << " T " << period << " beta " << deg;
        } else {
          EXPECT_LT(std::fabs(tdv[d] - fdv[d]), 0.01 * scale[d]) << names[d] << " T " << period << " beta " << deg;
        }
      }
    }
  }
  std::printf("compared %d cells, worst %.2f %%\n", compared, 100 * worst);
}

TEST(VesselCummins, QuadraticRollDampingMatchesItsEquivalentLinearisation) {
  REQUIRE_DATABASE();
  // Beam sea at the roll resonance, where the damping decides the amplitude: B44q |p| p in the time domain against
  // (8 / 3 pi) w phi_a B44q in the frequency domain, iterated on the amplitude. B44q = 5e7 kg m^2 roughly doubles the
  // damping at 0.3 m amplitude. The higher harmonics of |p| p carry 1/5 of the fundamental's work at 3 w, which
  // the resonance filters out: 3 %.
  const double b44q = 5e7, wave_amp = 0.3;
  Harness ref(1, scenario_dir);
  configure(ref, true);
  ref.set("quadratic_damping_roll", b44q);
  ref.initialize();
  const double period = 2 * pi / std::sqrt(ref.model->hydro_database().restoring(kRoll, kRoll) /
                                           ref.model->total_mass_diagonal()[kRoll]);
  const sk::Vector6cd fd = frequency_domain_rao(*ref.model, 2 * pi / period, 0.5 * pi, wave_amp);
  const sk::Vector6cd fd_linear = frequency_domain_rao(*ref.model, 2 * pi / period, 0.5 * pi, 0.0);
  const TimeDomainRao td = time_domain_rao(period, 0.5 * pi, wave_amp, 100.0, 10, b44q);
  std::printf("roll at T %.2f s: FD linearised %.4f, TD %.4f rad/m (linear part only: %.4f)\n", period,
              std::abs(fd[kRoll]), td.roll, std::abs(fd_linear[kRoll]));
  EXPECT_LT(std::abs(fd[kRoll]), 0.9 * std::abs(fd_linear[kRoll]));  // the term matters here
  EXPECT_NEAR(td.roll / std::abs(fd[kRoll]), 1.0, 0.03);
}

TEST(VesselCummins, LongWaves) {
  REQUIRE_DATABASE();
  // w <= 0.3 rad/s (wavelength >= 680 m, 20 hull lengths): the hull follows the surface: heave RAO -> 1, pitch and
  // roll -> the wave slope k times the heading's projection, which is below 0.01 rad/m in beam seas (k = 0.009).
  for (double w : {0.25, 0.3}) {
    const double period = 2 * pi / w;
    for (double deg : {0.0, 90.0, 180.0}) {
      if (w < 0.3 && deg != 90.0) continue;
      const TimeDomainRao td = time_domain_rao(period, deg * pi / 180.0, 0.5, 60.0, 2);
      std::printf("w %.2f beta %5.1f: heave %.4f m/m, pitch %.5f rad/m, roll %.5f rad/m\n", w, deg, td.heave, td.pitch,
                  td.roll);
      EXPECT_NEAR(td.heave, 1.0, 0.02) << w << " " << deg;
      if (deg == 90.0) {
        EXPECT_LT(td.pitch, 0.01) << w;
      }
    }
  }
}

TEST(VesselCummins, DecayPeriodsMatchTheFrequencyDomainNaturalPeriods) {
  REQUIRE_DATABASE();
  // Free decay in calm water from an offset in one DOF. Theory: the undamped natural frequency
  // w_n = sqrt(C / (M + A(w_n))) (fixed point; heave and pitch as their coupled 2x2 pair), and the damped period
  // T_n / sqrt(1 - zeta^2) with zeta from the logarithmic decrement of the same record. Tolerances: roll (zeta 0.07) 2 %; heave and pitch (zeta 0.16
  // and 0.24, from radiation) 8 %: so heavily damped, the released hull swings through frequencies well above w_n,
  // where A33 and A55 are smaller, in its first cycle (the measured cycle comes out 6-7 % short); the
  // frequency-domain agreement of the same model (the RAO test, within 0.7 %) is the sharper check.
  struct Case {
    const char* parameter;
    double offset;
    const char* output;
    int dof;
  };
  const Case cases[3] = {{"initial_down_position", 0.2, "cgShipMotion.ned.down", kHeave},
                         {"initial_roll", 0.1, "cgShipMotion.angularDisplacement.roll", kRoll},
                         {"initial_pitch", 0.02, "cgShipMotion.angularDisplacement.pitch", kPitch}};
  for (const Case& c : cases) {
    Harness h(1, scenario_dir);
    configure(h, true);
    h.set(c.parameter, c.offset);
    h.initialize();
    const auto& db = h.model->hydro_database();
    // Heave and pitch couple through C35 and A35 about the CG: their modes are the roots of the 2x2
    // det(C - w^2 (M + A(w))) = 0 (the mode nearer the uncoupled one); roll is taken uncoupled (sway is free).
    const sk::Matrix6d mrb = h.model->rigid_body_mass();
    auto natural = [&](double w) {
      const auto p = at_frequency(db, w, 0.0);
      if (c.dof == kRoll) return std::sqrt(db.restoring(kRoll, kRoll) / (mrb(kRoll, kRoll) + p.a(kRoll, kRoll)));
      Eigen::Matrix2d cm, mm;
      const int idx[2] = {kHeave, kPitch};
      for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j) {
          cm(i, j) = db.restoring(idx[i], idx[j]);
          mm(i, j) = mrb(idx[i], idx[j]) + p.a(idx[i], idx[j]);
        }
      Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix2d> es(cm, mm);
      const Eigen::Vector2d w2 = es.eigenvalues();
      // The mode whose shape is dominated by this DOF (its eigenvector component scaled by the stiffness).
      const int own = c.dof == kHeave ? 0 : 1;
      int best = 0;
      double best_share = -1.0;
      for (int k = 0; k < 2; ++k) {
        const Eigen::Vector2d v = es.eigenvectors().col(k);
        const double e_own = cm(own, own) * v(own) * v(own), e_other = cm(1 - own, 1 - own) * v(1 - own) * v(1 - own);
        const double share = e_own / (e_own + e_other);
        if (share > best_share) {
          best_share = share;
          best = k;
        }
      }
      return std::sqrt(w2(best));
    };
    double wn = 1.3;
    for (int it = 0; it < 100; ++it) wn = natural(wn);
    std::vector<double> t, x;
    h.run(40.0, 0.01, [&](double tt) {
      t.push_back(tt);
      x.push_back(h.get(c.output));
    });
    // Upward zero crossings and the positive peaks between them.
    std::vector<double> crossings, peaks;
    double peak = 0.0;
    for (std::size_t i = 1; i < x.size(); ++i) {
      peak = std::max(peak, x[i]);
      if (x[i - 1] < 0.0 && x[i] >= 0.0) {
        crossings.push_back(t[i - 1] + (t[i] - t[i - 1]) * (-x[i - 1]) / (x[i] - x[i - 1]));
        peak = 0.0;
      }
      if (x[i - 1] > 0.0 && x[i] <= 0.0 && !crossings.empty()) peaks.push_back(peak);
    }
    ASSERT_GE(crossings.size(), 2u) << c.parameter;
    const double td = crossings[1] - crossings[0];
    double zeta = 0.0;
    if (peaks.size() >= 2 && peaks[1] > 0.0) {
      const double delta = std::log(peaks[0] / peaks[1]);
      zeta = delta / std::sqrt(4 * pi * pi + delta * delta);
    } else {
      zeta = std::log(c.offset / peaks[0]) / (2 * pi);  // from the release to the first positive peak
    }
    const double tn_measured = td * std::sqrt(1 - zeta * zeta);
    std::printf("%s: decay period %.3f s, zeta %.3f, undamped %.3f s; frequency domain %.3f s\n", sk::dof_name(c.dof),
                td, zeta, tn_measured, 2 * pi / wn);
    EXPECT_NEAR(tn_measured / (2 * pi / wn), 1.0, c.dof == kRoll ? 0.02 : 0.08) << c.parameter;
  }
}

// Positive peaks of a free roll decay from `initial_roll` with the given extra roll damping.
std::vector<double> roll_decay_peaks(double linear, double quadratic) {
  Harness h(1, scenario_dir);
  configure(h, true);
  h.set("linear_damping_roll", linear);
  h.set("quadratic_damping_roll", quadratic);
  h.set("initial_roll", 8.0 * pi / 180.0);
  h.initialize();
  std::vector<double> x, peaks;
  h.run(30.0, 0.01, [&](double) { x.push_back(h.get("cgShipMotion.angularDisplacement.roll")); });
  for (std::size_t i = 1; i + 1 < x.size(); ++i)
    if (x[i] > 0.0 && x[i] >= x[i - 1] && x[i] > x[i + 1]) peaks.push_back(x[i]);
  return peaks;
}

TEST(VesselCummins, RollDecayWithQuadraticDampingLosesTheEnergyOfItsEquivalentLinearDamping) {
  REQUIRE_DATABASE();
  // Free roll decay of the default Gunnerus (gunnerus_vessel.json: no linear_damping_roll; the database's viscous
  // roll damping from Ikeda) with an extra quadratic term B_q |p| p, B_q = 5e6 kg m^2 (20 times Ikeda's eddy term, so
  // that it is measurable), against the same hull with the equivalent linear damping (8 / 3 pi) w_n phi B_q instead,
  // phi the geometric mean of the two peaks of the quadratic run's second cycle: equal energy per cycle means equal
  // logarithmic decrements over that cycle. Both runs share the radiation damping and the roll-sway coupling of the
  // free hull, which is why the decrement is not compared with B44 / (2 w (I + A)) of roll alone (the coupled mode
  // decays about 15 % slower than that). Tolerance 3 %: the amplitude falls by a quarter within the cycle, and the
  // geometric mean stands for the amplitude only to second order in the decrement.
  Harness ref(1, scenario_dir);
  configure(ref, true);
  ref.initialize();
  const auto& db = ref.model->hydro_database();
  ASSERT_TRUE(db.viscous_roll_damping.has_value());
  ASSERT_GT(db.viscous_roll_damping->quadratic_kg_m2, 0.0);
  const double i44 = ref.model->rigid_body_mass()(kRoll, kRoll);
  double wn = 1.2;
  for (int it = 0; it < 100; ++it) {
    wn = std::sqrt(db.restoring(kRoll, kRoll) / (i44 + at_frequency(db, wn, 0.0).a(kRoll, kRoll)));
  }
  const double bq = 5e6;
  const std::vector<double> quad = roll_decay_peaks(0.0, bq);
  ASSERT_GE(quad.size(), 3u);
  const double phi = std::sqrt(quad[1] * quad[2]);
  const double b_lin = 8.0 / (3.0 * pi) * wn * phi * bq;
  const std::vector<double> lin = roll_decay_peaks(b_lin, 0.0);
  const std::vector<double> bare = roll_decay_peaks(0.0, 0.0);
  ASSERT_GE(lin.size(), 3u);
  ASSERT_GE(bare.size(), 3u);
  const double d_quad = std::log(quad[1] / quad[2]), d_lin = std::log(lin[1] / lin[2]);
  const double d_bare = std::log(bare[1] / bare[2]);
  std::printf("roll decay, second cycle at %.2f deg: decrement %.4f with B_q = %.3g, %.4f with its equivalent "
              "%.4g N m s, %.4f without either (the hull's radiation and Ikeda damping)\n",
              phi * 180.0 / pi, d_quad, bq, d_lin, b_lin, d_bare);
  EXPECT_GT(d_quad - d_bare, 0.3 * d_bare);  // the term matters here
  EXPECT_NEAR(d_quad / d_lin, 1.0, 0.03);
}

#undef REQUIRE_DATABASE  // file-local (the tests of an area may be batched into one unity source)
