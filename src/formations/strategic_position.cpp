#include "formations/strategic_position.h"

#include <algorithm>

namespace pg {

double offsideLineX(double second_last_opponent_x, double ball_x) {
  return std::max({second_last_opponent_x, ball_x, 0.0});
}

Vec2 strategicPosition(const Formation& formation, const FormationSet& set, int unum, const Vec2& ball,
                       double offside_line_x, const PositionLimits& limits) {
  const int index = std::clamp(unum, 1, kTeamSize) - 1;
  const Role& role = set.roles()[formation.role[index]];
  Vec2 pos = formation.home[index] + role.attraction.cwiseProduct(ball);
  pos.x() = std::clamp(pos.x(), role.min_x, role.max_x);
  if (role.behind_ball) pos.x() = std::min(pos.x(), ball.x());
  // The field and the offside line come last: they are hard limits, the role band is a preference.
  const double max_x = std::min(limits.half_length - limits.field_margin, offside_line_x - limits.onside_margin);
  const double min_x = -(limits.half_length - limits.field_margin);
  pos.x() = std::clamp(pos.x(), min_x, std::max(min_x, max_x));
  pos.y() = std::clamp(pos.y(), -(limits.half_width - limits.field_margin), limits.half_width - limits.field_margin);
  return pos;
}

}  // namespace pg
