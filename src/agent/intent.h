#pragma once
// What the player has decided to do this cycle, before it becomes a command. Keeping the decision
// apart from command generation lets tests check "who does what" without a world model.
#include <string_view>
#include <variant>

#include "common/geom/vector2.h"

namespace pg {

namespace intent {
struct Teleport { Vec2 pos; };            // (move) to a formation position
struct FaceBall {};                       // stand still, body towards the ball
struct SearchBall {};                     // the ball is lost: look for it
// Run to the ball's earliest reachable point; `urgent` (a set play to take) spends all stamina.
struct InterceptBall { bool urgent = false; };
struct Pass { int receiver_unum = 0; Vec2 target = Vec2::Zero(); };  // receiver 0: kick to the point
struct Dribble { Vec2 toward = Vec2::Zero(); };
struct Shoot { Vec2 target = Vec2::Zero(); };
struct Catch {};                          // goalie catch
struct Clear { Vec2 target = Vec2::Zero(); };  // goalie kicks the ball away from our goal
struct GoTo { Vec2 pos = Vec2::Zero(); double max_power = 100.0; double tolerance = 1.0; };
}  // namespace intent

using Intent = std::variant<intent::Teleport, intent::FaceBall, intent::SearchBall, intent::InterceptBall,
                            intent::Pass, intent::Dribble, intent::Shoot, intent::Catch, intent::Clear,
                            intent::GoTo>;

std::string_view intentName(const Intent& intent);

}  // namespace pg
