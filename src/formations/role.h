#pragma once
// A player's role in the formation: what kind of player it is and how it follows the ball.
#include <optional>
#include <string>
#include <string_view>

#include "common/geom/vector2.h"

namespace pg {

enum class RoleKind { Goalkeeper, Defender, Midfielder, Forward };

std::string_view toString(RoleKind kind);
std::optional<RoleKind> parseRoleKind(std::string_view text);

struct Role {
  std::string name;
  RoleKind kind = RoleKind::Defender;
  // Strategic position = home + attraction (component-wise) * ball position.
  Vec2 attraction{0.0, 0.0};
  // Band of x the role keeps to in play.
  double min_x = -52.5;
  double max_x = 52.5;
  // A role that must never stand in front of the ball (defenders, goalkeeper).
  bool behind_ball = false;
};

}  // namespace pg
