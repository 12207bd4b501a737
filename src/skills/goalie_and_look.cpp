// Goalie catch and kick-out, and where to point the head.
#include <algorithm>
#include <cmath>

#include "skills/skills.h"

namespace pg::skills {

std::optional<BodyCommand> goalieCatch(const WorldModel& wm) {
  if (!wm.ballCatchable()) return std::nullopt;
  // catch acts when received, on the ball where it is now.
  const ServerParam& sp = wm.serverParam();
  double dir = (directionOf(wm.ball().rel_pos) - wm.self().body).degrees();
  // The catch area is a rectangle along the catch direction, 1 m wide. A ball just beyond its length
  // is still inside near a corner: turn the catch direction off the ball by up to asin(0.45 / d).
  const double d = wm.ball().rel_pos.norm();
  const double length = wm.self().type.catchableAreaLengthMin(sp);
  if (d > length) {
    const double offset = std::asin(std::min(0.45 * sp.catchable_area_w / d, 1.0)) * kDegPerRad;
    dir += dir > 0.0 ? -offset : offset;  // towards the body direction keeps it inside the +-90 limit
  }
  return BodyCommand::catchBall(std::clamp(dir, sp.min_catch_angle, sp.max_catch_angle));
}

BodyCommand goalieKickOut(const WorldModel& wm, const Vec2& target, int max_kicks) {
  return kickTo(wm, target, wm.serverParam().ball_speed_max, max_kicks);
}

LookCommands lookAtBallAndPlay(const WorldModel& wm, const BodyCommand& body_this_cycle) {
  const Self& self = wm.self();
  const ServerParam& sp = wm.serverParam();
  LookCommands out;
  // Body and position after this cycle's command.
  AngleDeg body_next = self.body;
  if (body_this_cycle.kind == BodyCommand::Kind::Turn)
    body_next += AngleDeg(std::clamp(body_this_cycle.power, sp.minmoment, sp.maxmoment) /
                          (1.0 + self.type.inertia_moment * self.vel.norm()));
  const Vec2 self_next = self.pos + self.vel;

  const double confidence = wm.ballConfidence();
  double neck_target = 0.0;
  if (confidence > 0.0) {
    const Vec2 ball_next = wm.ballPositionIn(1);
    neck_target = (directionOf(ball_next - self_next) - body_next).degrees();
  }
  const double ball_dist_now = (wm.ball().pos - self.pos).norm();
  if (wm.ballKickable() && ball_dist_now < sp.visible_distance - 1.0 && wm.ball().vel.norm() < 0.3) {
    // The ball at our feet is sensed anyway (the close form within visible_distance) and barely moves:
    // look at the play instead, sweeping 40 degrees either side of the way forward every two cycles.
    const double sweep = (wm.cycle() / 2) % 2 == 0 ? 40.0 : -40.0;
    neck_target = (directionOf(Vec2(ServerParam::kPitchLength / 2, 0.0) - self_next) - body_next).degrees() + sweep;
  }
  if (confidence < 0.5) {
    // Unsure where the ball is: scan left, centre, right, holding each for one see period (1, 2 or 3
    // cycles for narrow, normal, wide), so that the three views together cover about 3x the cone.
    const int period = self.view_width == ViewWidth::Narrow ? 1 : (self.view_width == ViewWidth::Normal ? 2 : 3);
    const int phase = ((wm.time().cycle + wm.time().stoppage) / period) % 3;
    neck_target = (phase - 1) * std::min(sp.maxneckang, viewAngleDeg(self.view_width) * 0.5);
  }
  neck_target = std::clamp(neck_target, sp.minneckang, sp.maxneckang);
  const double moment = neck_target - self.neck.degrees();
  if (std::fabs(moment) >= 0.5) out.turn_neck = moment;

  // Narrow vision sees every cycle: good when the ball is close and its direction fits the 60-deg
  // cone; otherwise normal, and wide while searching.
  ViewWidth wanted = ViewWidth::Normal;
  const double ball_dist = ball_dist_now;
  const double ball_off_head =
      std::fabs((directionOf(wm.ball().pos - self_next) - (body_next + AngleDeg(neck_target))).degrees());
  if (confidence < 0.3) wanted = ViewWidth::Wide;
  else if (confidence > 0.9 && ball_dist < 10.0 && ball_off_head < 20.0) wanted = ViewWidth::Narrow;
  if (wanted != self.view_width) out.change_view = wanted;
  return out;
}

CommandSet withLook(const WorldModel& wm, const BodyCommand& body) {
  CommandSet set;
  set.body = body;
  const LookCommands look = lookAtBallAndPlay(wm, body);
  set.turn_neck = look.turn_neck;
  set.change_view = look.change_view;
  return set;
}

}  // namespace pg::skills
