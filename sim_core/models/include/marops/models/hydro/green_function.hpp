#pragma once
// Deep-water 2-D pulsating-source Green function (docs/models/hydrodynamics.md, "Green function"). Time factor
// e^{i omega t}, z up, fluid z < 0, K = omega^2 / g. For a source at (eta, zeta), field point (y, z):
//   G = ln r1 - ln r2 - 2 PV int_0^inf e^{k (z + zeta)} cos(k (y - eta)) / (k - K) dk
//       + 2 pi i e^{K (z + zeta)} cos(K (y - eta))
// r1 = |p - q|, r2 = |p - q'| with q' = (eta, -zeta) the image. With the principal-value integral in the closed form
// Re[e^Z E1(Z)] - pi e^{K Y} sin(K |x|), Z = K (Y + i |x|), Y = z + zeta, x = y - eta, it is evaluated as
//   G = ln r1 + ln r2 + 2 ln K - 2 Re[e^Z E1(Z) + ln Z] + 2 pi e^{K Y} (sin K|x| + i cos K x),
// where the last three terms ("regular part") are bounded and continuous. G_z = K G on z = 0, and
// G -> 2 pi i e^{K Y} e^{-i K |x|} far away (outgoing waves).
#include <complex>

namespace marops::models::hydro {

struct GreenValue {
  std::complex<double> value;
  std::complex<double> dy;  // derivative with respect to the field point's y
  std::complex<double> dz;  // derivative with respect to the field point's z
};

// The regular part (everything but ln r1 + ln r2). K > 0, z + zeta <= 0, and not (x = 0 and z + zeta = 0).
GreenValue green_regular_part(double K, double y, double z, double eta, double zeta);

// The full G (regular part plus ln r1 + ln r2); p != q.
GreenValue green_function(double K, double y, double z, double eta, double zeta);

// Integral of ln |p - q| over the straight segment q in [a, b] and its gradient with respect to p (exact). For p on
// the segment the normal component of the gradient is ambiguous (+-pi, the two sides): callers set it themselves.
struct LogSegmentIntegral {
  double value = 0.0;
  double dy = 0.0;
  double dz = 0.0;
};
LogSegmentIntegral log_segment_integral(double py, double pz, double ay, double az, double by, double bz);

}  // namespace marops::models::hydro
