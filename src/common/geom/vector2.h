#pragma once
// 2-D points and vectors in the global frame: origin at the centre spot, +x towards the right goal,
// +y towards the bottom touchline, angles measured from +x towards +y (as rcssserver has them).
#include <Eigen/Core>

#include "common/geom/angle.h"

namespace pg {

using Vec2 = Eigen::Vector2d;

inline Vec2 polar(double length, AngleDeg dir) { return {length * dir.cos(), length * dir.sin()}; }
inline Vec2 unitVector(AngleDeg dir) { return polar(1.0, dir); }

// Direction of a vector; the zero vector has direction 0 (as rcssserver's Vector::th does).
inline AngleDeg directionOf(const Vec2& v) {
  if (v.x() == 0.0 && v.y() == 0.0) return AngleDeg(0.0);
  return AngleDeg::fromRadians(std::atan2(v.y(), v.x()));
}

inline double distance(const Vec2& a, const Vec2& b) { return (a - b).norm(); }

// Rotates v by the given angle (counter-clockwise in math terms, clockwise on a y-down monitor).
inline Vec2 rotated(const Vec2& v, AngleDeg by) {
  const double c = by.cos(), s = by.sin();
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}

// z-component of the 3-D cross product; > 0 when b lies counter-clockwise of a.
inline double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

}  // namespace pg
