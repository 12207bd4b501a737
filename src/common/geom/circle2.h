#pragma once
#include "common/geom/vector2.h"

namespace pg {

struct Circle2 {
  Vec2 center;
  double radius = 0.0;

  bool contains(const Vec2& p) const { return (p - center).squaredNorm() <= radius * radius; }
};

}  // namespace pg
