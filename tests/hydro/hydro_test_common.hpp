#pragma once
// What the 2-D section tests share: the mode indices and the sea-water constants they are written in.
#include "marops/core/math/constants.hpp"
#include "marops/models/hydro/section_bem.hpp"

namespace hydro = marops::models::hydro;
using hydro::kHeave;
using hydro::kRoll;
using hydro::kSway;

namespace hydro_test {
constexpr double kPi = marops::math::pi;
constexpr double kRho = 1025.0;  // kg/m^3
constexpr double kG = 9.81;      // m/s^2
}  // namespace hydro_test
