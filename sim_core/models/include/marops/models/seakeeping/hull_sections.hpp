#pragma once
// Stations as 2-D section contours for sectional (strip) hydrodynamics (docs/models/hull.md).
#include <Eigen/Core>
#include <vector>

#include "marops/models/seakeeping/hull_offsets.hpp"

namespace marops::models::seakeeping {

// One station: x_m forward of the aft end of the table; contour = starboard half, points (y, z) with y >= 0 and z up
// from the waterline (negative below), from the keel (y = 0) to the waterline (z = 0). Consecutive points are joined
// by straight lines; the section of the table between waterlines is exactly that polygon.
struct Station {
  double x_m = 0.0;
  std::vector<Eigen::Vector2d> contour;
};

// The stations that cut the waterplane (half-breadth > 0 at the draught), aft to forward. A station whose lowest
// cells are zero width starts at the highest of those (the keel); one with hull on its lowest waterline starts there
// with a flat bottom. Throws Error(config) for a draught outside the table.
std::vector<Station> station_contours(const HullOffsets& hull, double draught_m);

// Area below the waterline of a contour, both sides: 2 int y dz (shoelace over the closed half-section).
double section_area_m2(const Station& station);

}  // namespace marops::models::seakeeping
