#include "marops/models/ocean/directional_estimate.hpp"

#include <cmath>
#include <complex>
#include <string>

#include "marops/core/error.hpp"
#include "marops/core/math/constants.hpp"
#include "marops/core/math/dft.hpp"

namespace marops::models::ocean {

using math::pi;

DirectionalMoments estimate_directional_moments(const std::vector<double>& eta, const std::vector<double>& sn,
                                                const std::vector<double>& se, double dt, std::size_t length) {
  if (eta.size() != sn.size() || eta.size() != se.size()) {
    throw_config("directional estimate: the elevation and slope series differ in length");
  }
  if (!(dt > 0.0)) throw_config("directional estimate: time step must be > 0 s");
  if (length < 16 || length > eta.size()) {
    throw_config("directional estimate: segment length " + std::to_string(length) + ": expected 16.." +
                 std::to_string(eta.size()) + " samples");
  }
  const std::size_t bins = length / 2 + 1;
  std::vector<double> window(length);
  double window_power = 0.0;
  for (std::size_t n = 0; n < length; ++n) {
    window[n] = 0.5 - 0.5 * std::cos(2.0 * pi * static_cast<double>(n) / static_cast<double>(length));
    window_power += window[n] * window[n];
  }
  std::vector<double> c_ee_eta(bins), q_n(bins), q_e(bins), c_nn(bins), c_ee(bins), c_ne(bins);
  std::vector<double> seg_eta(length), seg_n(length), seg_e(length);
  std::size_t segments = 0;
  for (std::size_t start = 0; start + length <= eta.size(); start += length / 2) {
    // remove each segment's mean, then window
    double m0 = 0.0, m1 = 0.0, m2 = 0.0;
    for (std::size_t n = 0; n < length; ++n) m0 += eta[start + n], m1 += sn[start + n], m2 += se[start + n];
    m0 /= length, m1 /= length, m2 /= length;
    for (std::size_t n = 0; n < length; ++n) {
      seg_eta[n] = window[n] * (eta[start + n] - m0);
      seg_n[n] = window[n] * (sn[start + n] - m1);
      seg_e[n] = window[n] * (se[start + n] - m2);
    }
    const auto x = math::real_dft(seg_eta), xn = math::real_dft(seg_n), xe = math::real_dft(seg_e);
    for (std::size_t k = 0; k < bins; ++k) {
      c_ee_eta[k] += std::norm(x[k]);
      const std::complex<double> cross_n = std::conj(x[k]) * xn[k], cross_e = std::conj(x[k]) * xe[k];
      q_n[k] += cross_n.imag();
      q_e[k] += cross_e.imag();
      c_nn[k] += std::norm(xn[k]);
      c_ee[k] += std::norm(xe[k]);
      c_ne[k] += (std::conj(xn[k]) * xe[k]).real();
    }
    ++segments;
  }
  DirectionalMoments out;
  out.bin_width_rad_s = 2.0 * pi / (static_cast<double>(length) * dt);
  // one-sided density: S_k d_omega = 2 |X_k|^2 / (L sum w^2) per segment (Parseval), averaged over the segments
  const double scale = 2.0 / (static_cast<double>(length) * window_power * static_cast<double>(segments)) /
                       out.bin_width_rad_s;
  for (std::size_t k = 1; k + 1 < bins; ++k) {  // the mean and the Nyquist bin are dropped
    out.omega_rad_s.push_back(static_cast<double>(k) * out.bin_width_rad_s);
    out.density.push_back(c_ee_eta[k] * scale);
    const double slope = c_nn[k] + c_ee[k];
    const double norm1 = std::sqrt(c_ee_eta[k] * slope);
    const bool ok = norm1 > 0.0 && slope > 0.0;
    out.a1.push_back(ok ? q_n[k] / norm1 : 0.0);
    out.b1.push_back(ok ? q_e[k] / norm1 : 0.0);
    out.a2.push_back(ok ? (c_nn[k] - c_ee[k]) / slope : 0.0);
    out.b2.push_back(ok ? 2.0 * c_ne[k] / slope : 0.0);
  }
  return out;
}

DirectionalSummary summarise_directional_moments(const DirectionalMoments& m, double omega_min, double omega_max) {
  DirectionalSummary s;
  double weight = 0.0;
  for (std::size_t k = 0; k < m.omega_rad_s.size(); ++k) {
    if (m.omega_rad_s[k] < omega_min || m.omega_rad_s[k] > omega_max) continue;
    const double w = m.density[k];
    weight += w;
    s.a1 += w * m.a1[k];
    s.b1 += w * m.b1[k];
    s.a2 += w * m.a2[k];
    s.b2 += w * m.b2[k];
  }
  s.variance_m2 = weight * m.bin_width_rad_s;
  if (weight > 0.0) s.a1 /= weight, s.b1 /= weight, s.a2 /= weight, s.b2 /= weight;
  s.theta1_rad = std::atan2(s.b1, s.a1);
  if (s.theta1_rad < 0.0) s.theta1_rad += 2.0 * pi;
  s.r1 = std::hypot(s.a1, s.b1);
  s.sigma1_rad = std::sqrt(2.0 * std::max(0.0, 1.0 - s.r1));
  return s;
}

double maximum_entropy_density(double a1, double b1, double a2, double b2, double theta) {
  const std::complex<double> c1(a1, b1), c2(a2, b2);
  const double denom = 1.0 - std::norm(c1);
  if (!(denom > 0.0)) return 0.0;  // |c1| = 1: a single direction, no density
  const std::complex<double> phi1 = (c1 - c2 * std::conj(c1)) / denom;
  const std::complex<double> phi2 = c2 - c1 * phi1;
  const std::complex<double> e1 = std::polar(1.0, -theta), e2 = std::polar(1.0, -2.0 * theta);
  const double numer = (1.0 - phi1 * std::conj(c1) - phi2 * std::conj(c2)).real();
  return numer / (2.0 * pi * std::norm(1.0 - phi1 * e1 - phi2 * e2));
}

}  // namespace marops::models::ocean
