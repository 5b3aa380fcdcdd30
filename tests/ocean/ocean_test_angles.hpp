#pragma once
// The angle constants the ocean tests are written in (one definition, so that the tests can be batched into unity
// sources).
#include "marops/core/math/constants.hpp"

namespace ocean_test {
using marops::math::pi;
constexpr double deg = pi / 180.0;  // one degree in radians
}  // namespace ocean_test
