#include "marops/models/hydro/green_function.hpp"

#include <cmath>

#include "marops/core/math/constants.hpp"
#include "marops/models/hydro/special_functions.hpp"

namespace marops::models::hydro {

namespace {
using cd = std::complex<double>;

double x_log_x2(double x, double h2) {
  const double r2 = x * x + h2;
  return r2 > 0.0 ? x * std::log(r2) : 0.0;
}
}  // namespace

GreenValue green_regular_part(double K, double y, double z, double eta, double zeta) {
  const double x = y - eta;
  const double ax = std::abs(x);
  const double Y = z + zeta;
  const cd Z(K * Y, K * ax);
  const double eKY = std::exp(K * Y);
  const double s = std::sin(K * ax);
  const double c = std::cos(K * ax);
  cd F = 0.0;
  cd R(-kEulerGamma, 0.0);
  if (Z.real() != 0.0 || Z.imag() != 0.0) {
    F = exp_e1(Z, cd(eKY * c, eKY * s));
    R = F + std::log(Z);
  }
  const double sgn = x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0);
  GreenValue g;
  g.value = 2.0 * std::log(K) - 2.0 * R.real() + 2.0 * math::pi * eKY * cd(s, c);
  // d/dy Re[F + ln Z] = Re[F i K sgn] (since (e^Z E1)' = e^Z E1 - 1/Z); d/dz Re[F + ln Z] = K Re F.
  g.dy = 2.0 * K * sgn * F.imag() + 2.0 * math::pi * K * eKY * cd(sgn * c, -sgn * s);
  g.dz = -2.0 * K * F.real() + 2.0 * math::pi * K * eKY * cd(s, c);
  return g;
}

GreenValue green_function(double K, double y, double z, double eta, double zeta) {
  GreenValue g = green_regular_part(K, y, z, eta, zeta);
  const double x = y - eta;
  const double r1s = x * x + (z - zeta) * (z - zeta);
  const double r2s = x * x + (z + zeta) * (z + zeta);
  g.value += 0.5 * std::log(r1s) + 0.5 * std::log(r2s);
  g.dy += x / r1s + x / r2s;
  g.dz += (z - zeta) / r1s + (z + zeta) / r2s;
  return g;
}

LogSegmentIntegral log_segment_integral(double py, double pz, double ay, double az, double by, double bz) {
  const double ty0 = by - ay;
  const double tz0 = bz - az;
  const double L = std::hypot(ty0, tz0);
  const double ty = ty0 / L;
  const double tz = tz0 / L;
  // Normal: the tangent turned clockwise.
  const double ny = tz;
  const double nz = -ty;
  const double u = (py - ay) * ty + (pz - az) * tz;
  const double h = (py - ay) * ny + (pz - az) * nz;
  const double h2 = h * h;
  // Angle subtended by the segment at p, signed like h.
  const double vay = ay - py, vaz = az - pz, vby = by - py, vbz = bz - pz;
  const double angle = -std::atan2(vay * vbz - vaz * vby, vay * vby + vaz * vbz);
  LogSegmentIntegral out;
  out.value = 0.5 * (x_log_x2(u, h2) - x_log_x2(u - L, h2)) - L + std::abs(h) * std::abs(angle);
  const double ra = u * u + h2;
  const double rb = (u - L) * (u - L) + h2;
  const double g_t = (ra > 0.0 && rb > 0.0) ? 0.5 * std::log(ra / rb) : 0.0;
  const double g_n = angle;
  out.dy = g_t * ty + g_n * ny;
  out.dz = g_t * tz + g_n * nz;
  return out;
}

}  // namespace marops::models::hydro
