#pragma once
// A ship section for 2-D hydrodynamics (docs/models/hydrodynamics.md, "Sections"). Coordinates in metres: y horizontal,
// z up, the still waterline at z = 0; the section is symmetric about y = 0 and given by its half with y >= 0, from the
// keel (y = 0, z = -T) to the waterline (y = b, z = 0).
#include <vector>

#include <Eigen/Core>

namespace marops::models::hydro {

// One straight panel of the half contour. The normal points out of the body into the fluid.
struct Panel {
  Eigen::Vector2d start;
  Eigen::Vector2d end;
  Eigen::Vector2d midpoint;
  Eigen::Vector2d normal;  // unit, (n_y, n_z)
  double length = 0.0;
};

class SectionContour {
 public:
  // points: keel first (y = 0, z < 0), waterline last (z = 0), y >= 0 and z <= 0 throughout, consecutive points
  // distinct, no segment along the centreline. Throws marops::Error(config) naming the offending point otherwise.
  explicit SectionContour(std::vector<Eigen::Vector2d> points);

  const std::vector<Eigen::Vector2d>& points() const { return points_; }
  double half_beam() const { return points_.back().x(); }
  double draft() const { return -points_.front().y(); }
  // Area of the full (both halves) submerged section, m^2.
  double area() const;
  // Vertical centre of the submerged area (z of the centre of buoyancy of the section, < 0), m.
  double centroid_z() const;

  // The same shape with `panels` panels (at least one per original segment, the original points kept, the rest shared
  // by length). Throws marops::Error(usage) if panels < number of segments.
  SectionContour refined(int panels) const;

  // Panels between consecutive points, keel to waterline.
  std::vector<Panel> panels() const;

 private:
  std::vector<Eigen::Vector2d> points_;
};

}  // namespace marops::models::hydro
