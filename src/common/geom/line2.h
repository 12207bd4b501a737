#pragma once
// Infinite lines and finite segments.
#include <algorithm>
#include <optional>

#include "common/geom/vector2.h"

namespace pg {

class Line2 {
 public:
  // The line through `point` with direction `dir` (need not be normalised, must not be zero).
  Line2(const Vec2& point, const Vec2& dir) : point_(point), dir_(dir.normalized()) {}
  static Line2 through(const Vec2& a, const Vec2& b) { return Line2(a, b - a); }
  static Line2 fromAngle(const Vec2& point, AngleDeg dir) { return Line2(point, unitVector(dir)); }

  const Vec2& point() const { return point_; }
  const Vec2& direction() const { return dir_; }

  // Foot of the perpendicular from p.
  Vec2 projection(const Vec2& p) const { return point_ + dir_ * dir_.dot(p - point_); }
  double distanceTo(const Vec2& p) const { return std::fabs(cross(dir_, p - point_)); }
  // Signed position of p's projection along the line, measured from point().
  double along(const Vec2& p) const { return dir_.dot(p - point_); }

  // Intersection with another line; none when they are parallel.
  std::optional<Vec2> intersection(const Line2& other) const {
    const double denom = cross(dir_, other.dir_);
    if (std::fabs(denom) < 1e-12) return std::nullopt;
    const double t = cross(other.point_ - point_, other.dir_) / denom;
    return point_ + dir_ * t;
  }

 private:
  Vec2 point_;
  Vec2 dir_;
};

struct Segment2 {
  Vec2 a;
  Vec2 b;

  double length() const { return (b - a).norm(); }
  Vec2 closestPoint(const Vec2& p) const {
    const Vec2 d = b - a;
    const double len2 = d.squaredNorm();
    if (len2 == 0.0) return a;
    const double t = std::clamp(d.dot(p - a) / len2, 0.0, 1.0);
    return a + d * t;
  }
  double distanceTo(const Vec2& p) const { return (closestPoint(p) - p).norm(); }
};

}  // namespace pg
