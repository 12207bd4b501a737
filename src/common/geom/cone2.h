#pragma once
// A circular sector: the points within `radius` of the apex whose direction from the apex lies within
// `half_angle` degrees of `direction`. The pass-course test of heuristic U1 and view cones are cones.
#include <limits>

#include "common/geom/vector2.h"

namespace pg {

struct Cone2 {
  Vec2 apex;
  AngleDeg direction;
  double half_angle = 0.0;  // degrees, in [0, 180]
  double radius = std::numeric_limits<double>::infinity();

  bool contains(const Vec2& p) const {
    const Vec2 d = p - apex;
    if (d.squaredNorm() > radius * radius) return false;
    if (d.x() == 0.0 && d.y() == 0.0) return true;
    return angleBetween(directionOf(d), direction) <= half_angle;
  }
};

}  // namespace pg
