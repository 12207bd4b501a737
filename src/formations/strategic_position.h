#pragma once
// Where a player stands when it does not go for the ball: its home position shifted towards the
// ball, kept inside its role's band, the field, and onside.
#include "common/geom/vector2.h"
#include "formations/formation.h"

namespace pg {

struct PositionLimits {
  double half_length = 52.5;
  double half_width = 34.0;
  double field_margin = 1.0;   // stay this far inside the touch and goal lines
  double onside_margin = 0.5;  // stay this far behind the offside line
};

// The x beyond which a teammate is offside: the further forward of the second-last opponent's x and
// the ball's x, but never behind the halfway line. `second_last_opponent_x` is in our own frame.
double offsideLineX(double second_last_opponent_x, double ball_x);

// home + attraction * ball, with x clamped to [min_x, max_x], behind the ball if the role asks so,
// inside the field and behind `offside_line_x`.
Vec2 strategicPosition(const Formation& formation, const FormationSet& set, int unum, const Vec2& ball,
                       double offside_line_x, const PositionLimits& limits = {});

}  // namespace pg
