#include "marops/models/hydro/section.hpp"

#include <cmath>
#include <sstream>

#include "marops/core/error.hpp"

namespace marops::models::hydro {

namespace {

std::string point_text(std::size_t index, const Eigen::Vector2d& p) {
  std::ostringstream out;
  out << "point " << index << " (y = " << p.x() << " m, z = " << p.y() << " m)";
  return out.str();
}

}  // namespace

SectionContour::SectionContour(std::vector<Eigen::Vector2d> points) : points_(std::move(points)) {
  if (points_.size() < 2) {
    throw_config("section contour: needs at least 2 points (keel and waterline), got " +
                 std::to_string(points_.size()));
  }
  double scale = 0.0;
  for (const auto& p : points_) scale = std::max(scale, p.cwiseAbs().maxCoeff());
  const double tol = 1e-9 * std::max(scale, 1.0);
  if (std::abs(points_.front().x()) > tol) {
    throw_config("section contour: the first point must be the keel on the centreline (y = 0), got " +
                 point_text(0, points_.front()));
  }
  points_.front().x() = 0.0;
  if (points_.front().y() >= -tol) {
    throw_config("section contour: the keel must be below the waterline (z < 0), got " +
                 point_text(0, points_.front()));
  }
  if (std::abs(points_.back().y()) > tol) {
    throw_config("section contour: the last point must be on the waterline (z = 0), got " +
                 point_text(points_.size() - 1, points_.back()));
  }
  points_.back().y() = 0.0;
  if (points_.back().x() <= tol) {
    throw_config("section contour: the waterline half-beam must be > 0, got " +
                 point_text(points_.size() - 1, points_.back()));
  }
  for (std::size_t i = 0; i < points_.size(); ++i) {
    const auto& p = points_[i];
    if (p.x() < -tol || p.y() > tol) {
      throw_config("section contour: points must have y >= 0 and z <= 0 (starboard half, submerged), got " +
                   point_text(i, p));
    }
    if (i > 0 && (p - points_[i - 1]).norm() <= tol) {
      throw_config("section contour: " + point_text(i, p) + " repeats the previous point");
    }
    if (i > 0 && std::abs(p.x()) <= tol && std::abs(points_[i - 1].x()) <= tol) {
      throw_config("section contour: the segment ending at " + point_text(i, p) +
                   " lies on the centreline y = 0 (a section is its half from the keel outwards)");
    }
  }
}

double SectionContour::area() const {
  // Shoelace over the half contour closed along the waterline and the centreline, doubled.
  double twice = 0.0;
  std::vector<Eigen::Vector2d> closed = points_;
  closed.emplace_back(0.0, 0.0);
  for (std::size_t i = 0; i + 1 < closed.size(); ++i) {
    twice += closed[i].x() * closed[i + 1].y() - closed[i + 1].x() * closed[i].y();
  }
  return std::abs(twice);
}

double SectionContour::centroid_z() const {
  double twice_area = 0.0;
  double moment = 0.0;
  std::vector<Eigen::Vector2d> closed = points_;
  closed.emplace_back(0.0, 0.0);
  for (std::size_t i = 0; i + 1 < closed.size(); ++i) {
    const double cross = closed[i].x() * closed[i + 1].y() - closed[i + 1].x() * closed[i].y();
    twice_area += cross;
    moment += (closed[i].y() + closed[i + 1].y()) * cross;
  }
  return moment / (3.0 * twice_area);
}

SectionContour SectionContour::refined(int panels) const {
  const int segments = static_cast<int>(points_.size()) - 1;
  if (panels < segments) {
    throw_usage("section contour: cannot refine " + std::to_string(segments) + " segments into " +
                std::to_string(panels) + " panels");
  }
  double total = 0.0;
  for (std::size_t i = 0; i + 1 < points_.size(); ++i) total += (points_[i + 1] - points_[i]).norm();
  // Share the panels by length (largest remainder), at least one per segment.
  std::vector<int> count(static_cast<std::size_t>(segments), 1);
  int left = panels - segments;
  std::vector<double> want(static_cast<std::size_t>(segments));
  for (int i = 0; i < segments; ++i) {
    const auto k = static_cast<std::size_t>(i);
    want[k] = panels * (points_[k + 1] - points_[k]).norm() / total - 1.0;
  }
  while (left > 0) {
    std::size_t best = 0;
    for (std::size_t k = 1; k < want.size(); ++k) {
      if (want[k] - count[k] + 1 > want[best] - count[best] + 1) best = k;
    }
    ++count[best];
    --left;
  }
  std::vector<Eigen::Vector2d> out;
  out.push_back(points_.front());
  for (std::size_t k = 0; k < count.size(); ++k) {
    for (int j = 1; j <= count[k]; ++j) {
      const double s = static_cast<double>(j) / count[k];
      out.push_back((1.0 - s) * points_[k] + s * points_[k + 1]);
    }
  }
  out.back() = points_.back();
  return SectionContour(std::move(out));
}

std::vector<Panel> SectionContour::panels() const {
  std::vector<Panel> out;
  out.reserve(points_.size() - 1);
  for (std::size_t i = 0; i + 1 < points_.size(); ++i) {
    Panel p;
    p.start = points_[i];
    p.end = points_[i + 1];
    p.midpoint = 0.5 * (p.start + p.end);
    const Eigen::Vector2d d = p.end - p.start;
    p.length = d.norm();
    // Keel to waterline runs anticlockwise around the body: the outward normal is the tangent turned clockwise.
    p.normal = Eigen::Vector2d(d.y(), -d.x()) / p.length;
    out.push_back(p);
  }
  return out;
}

}  // namespace marops::models::hydro
