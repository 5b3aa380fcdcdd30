#pragma once
// Frames of the vessel model (Fossen 2011, ch. 2): the zyx Euler rotation body -> NED and the cross product, on plain
// arrays (row-major 3x3). Internal to the vessel model's sources.
#include <cmath>

namespace marops::models::vessel_frames {

constexpr double pi = 3.14159265358979323846;

inline void cross(const double* a, const double* b, double* out) {
  out[0] = a[1] * b[2] - a[2] * b[1];
  out[1] = a[2] * b[0] - a[0] * b[2];
  out[2] = a[0] * b[1] - a[1] * b[0];
}

// Rotation body -> NED (zyx Euler angles), row-major.
inline void rotation(double roll, double pitch, double yaw, double* r) {
  const double cf = std::cos(roll), sf = std::sin(roll), ct = std::cos(pitch), st = std::sin(pitch);
  const double cp = std::cos(yaw), sp = std::sin(yaw);
  r[0] = cp * ct;
  r[1] = -sp * cf + cp * st * sf;
  r[2] = sp * sf + cp * cf * st;
  r[3] = sp * ct;
  r[4] = cp * cf + sf * st * sp;
  r[5] = -cp * sf + st * sp * cf;
  r[6] = -st;
  r[7] = ct * sf;
  r[8] = ct * cf;
}
inline void rotate(const double* r, const double* v, double* out) {  // R v
  for (int i = 0; i < 3; ++i) out[i] = r[3 * i] * v[0] + r[3 * i + 1] * v[1] + r[3 * i + 2] * v[2];
}
inline void rotate_transposed(const double* r, const double* v, double* out) {  // R^T v
  for (int i = 0; i < 3; ++i) out[i] = r[i] * v[0] + r[3 + i] * v[1] + r[6 + i] * v[2];
}

}  // namespace marops::models::vessel_frames
