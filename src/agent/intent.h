#pragma once
// What the player has decided to do this cycle, before it becomes a command. Keeping the decision
// apart from command generation lets tests check "who does what" without a world model.
#include <string_view>
#include <variant>

#include "common/geom/vector2.h"

namespace pg {

namespace intent {
struct Teleport { Vec2 pos; };            // (move) to a formation position
// Stand still, body towards the ball when it is off by more than `tolerance` degrees.
struct FaceBall { double tolerance = 10.0; };
struct SearchBall {};                     // the ball is lost: look for it
// Run to the ball's earliest reachable point; `urgent` (a set play to take) spends all stamina.
// `max_power` caps the dash (UvA's deMeer5 dashes at 30 * recovery when tired); `goalie_close` tries
// UvA's close goalie intercept first (BasicPlayer::interceptCloseGoalie: a dash along the body line,
// backwards too where the server allows it).
struct InterceptBall { bool urgent = false; double max_power = 100.0; bool goalie_close = false; };
struct Pass { int receiver_unum = 0; Vec2 target = Vec2::Zero(); };  // receiver 0: kick to the point
struct Dribble { Vec2 toward = Vec2::Zero(); };
struct Shoot { Vec2 target = Vec2::Zero(); };
struct Catch {};                          // goalie catch
// The goalie kicks the ball away from our goal; end_speed < 0: as fast as it goes, else the speed the
// ball should still have at the target (UvA's kickTo).
struct Clear { Vec2 target = Vec2::Zero(); double end_speed = -1.0; };
// turn_angle: turn first when the target is off by more than this (degrees; 0: the skill's default).
struct GoTo { Vec2 pos = Vec2::Zero(); double max_power = 100.0; double tolerance = 1.0; double turn_angle = 0.0; };
struct TurnTo { Vec2 point = Vec2::Zero(); double tolerance = 10.0; };  // stand, body towards a point
}  // namespace intent

using Intent = std::variant<intent::Teleport, intent::FaceBall, intent::SearchBall, intent::InterceptBall,
                            intent::Pass, intent::Dribble, intent::Shoot, intent::Catch, intent::Clear,
                            intent::GoTo, intent::TurnTo>;

std::string_view intentName(const Intent& intent);

}  // namespace pg
