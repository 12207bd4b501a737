#pragma once
// Which end a team attacks, and the one place where the right team's mirrored frame is handled.
// rcssserver plays the right team in a frame rotated by 180 degrees: local = -global, and
// local angle = global angle + 180. Only `move` arguments use it on the wire, but a right-side
// player that wants "our goal is at -x" reasoning works in its local frame throughout.
#include <optional>
#include <string_view>

#include "common/geom/vector2.h"

namespace pg {

enum class Side { Left, Right };

inline Side opposite(Side s) { return s == Side::Left ? Side::Right : Side::Left; }
inline char sideChar(Side s) { return s == Side::Left ? 'l' : 'r'; }
inline std::optional<Side> sideFromChar(char c) {
  if (c == 'l') return Side::Left;
  if (c == 'r') return Side::Right;
  return std::nullopt;
}

class SideFrame {
 public:
  explicit SideFrame(Side side) : side_(side) {}
  Side side() const { return side_; }
  double sign() const { return side_ == Side::Left ? 1.0 : -1.0; }

  Vec2 toGlobal(const Vec2& local) const { return local * sign(); }
  Vec2 toLocal(const Vec2& global) const { return global * sign(); }
  AngleDeg toGlobal(AngleDeg local) const { return side_ == Side::Left ? local : local + AngleDeg(180.0); }
  AngleDeg toLocal(AngleDeg global) const { return toGlobal(global); }

 private:
  Side side_;
};

}  // namespace pg
