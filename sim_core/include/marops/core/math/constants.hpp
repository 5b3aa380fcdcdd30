#pragma once
// Mathematical constants and unit conversions shared by the core, the models, the protocol and the applications.
// Everything inside the simulator is SI (radians, metres, seconds); degrees appear only at the edges (messages, text).

namespace marops::math {

constexpr double pi = 3.14159265358979323846;
constexpr double two_pi = 2.0 * pi;   // exact: doubling only changes the exponent
constexpr double half_pi = 0.5 * pi;  // exact for the same reason

// Default acceleration of gravity (m/s^2) of the models' parameters (each model takes g as a parameter).
constexpr double default_gravity_m_s2 = 9.81;

// Degrees to radians: deg * (pi / 180), one rounding of the factor, one of the product.
constexpr double deg_to_rad(double deg) { return deg * (pi / 180.0); }
// Radians to degrees: rad * (180 / pi).
constexpr double rad_to_deg(double rad) { return rad * (180.0 / pi); }

}  // namespace marops::math
