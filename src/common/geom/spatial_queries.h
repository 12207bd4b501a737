#pragma once
// The few spatial questions that pass heuristics and the world model ask about a set of positions.
// They take positions as a span and answer with indices, so callers keep their own object identities.
#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include "common/geom/circle2.h"
#include "common/geom/cone2.h"

namespace pg {

inline std::vector<std::size_t> indicesInCone(std::span<const Vec2> points, const Cone2& cone) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (cone.contains(points[i])) out.push_back(i);
  return out;
}

inline std::size_t countInCircle(std::span<const Vec2> points, const Circle2& circle) {
  std::size_t n = 0;
  for (const Vec2& p : points) n += circle.contains(p) ? 1 : 0;
  return n;
}

struct ClosestPoint {
  std::size_t index;
  double distance;
};

inline std::optional<ClosestPoint> closestTo(std::span<const Vec2> points, const Vec2& target) {
  std::optional<ClosestPoint> best;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double d = (points[i] - target).norm();
    if (!best || d < best->distance) best = ClosestPoint{i, d};
  }
  return best;
}

}  // namespace pg
