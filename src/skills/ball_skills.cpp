// Kicking, passing, dribbling and shooting.
#include <algorithm>
#include <cmath>

#include "skills/skills.h"
#include "worldmodel/ball_model.h"

namespace pg::skills {
namespace {

KickState kickStateOf(const WorldModel& wm) {
  KickState s;
  s.ball_rel = wm.ball().rel_pos;
  s.ball_vel = wm.ball().vel;
  s.self_vel = wm.self().vel;
  s.body = wm.self().body;
  return s;
}

bool insidePitch(const Vec2& p, double margin) {
  return std::fabs(p.x()) <= ServerParam::kPitchLength / 2 - margin &&
         std::fabs(p.y()) <= ServerParam::kPitchWidth / 2 - margin;
}

double nearestOpponentDistance(const WorldModel& wm, const Vec2& p) {
  double best = 1e9;
  for (const Player* o : wm.opponents())
    if (o->confidence(wm.cycle()) > 0.0) best = std::min(best, (o->pos - p).norm());
  return best;
}

}  // namespace

KickPlan planKick(const WorldModel& wm, const Vec2& target, double speed, int max_kicks) {
  if (!wm.ballKickable()) return {};
  const ServerParam& sp = wm.serverParam();
  const Vec2 direction = target - wm.ball().pos;
  if (direction.norm() < 1e-6) return {};
  const Vec2 wanted = direction.normalized() * std::clamp(speed, 0.0, sp.ball_speed_max);
  // At our own set play the kicker may touch the ball only once (a second touch is a free kick fault).
  if (wm.isOurSetPlay()) max_kicks = 1;
  return KickPlanner(sp, wm.self().type).plan(kickStateOf(wm), wanted, max_kicks);
}

BodyCommand kickTo(const WorldModel& wm, const Vec2& target, double speed, int max_kicks) {
  const KickPlan plan = planKick(wm, target, speed, max_kicks);
  if (plan.steps.empty()) return BodyCommand::none();
  return BodyCommand::kick(plan.steps.front().power, plan.steps.front().dir);
}

double passSpeed(double distance, const ServerParam& sp, double arrival_speed) {
  const double v0 = ballFirstSpeedForArrival(distance, arrival_speed, sp.ball_decay);
  return std::clamp(v0, std::min(arrival_speed, sp.ball_speed_max), sp.ball_speed_max);
}

Vec2 leadPassTarget(const WorldModel& wm, const Player& receiver) {
  const ServerParam& sp = wm.serverParam();
  const PlayerType& type = wm.playerType(receiver.type_id < 0 ? 0 : receiver.type_id);
  Vec2 target = receiver.pos;
  // Twice: the ball's travel time depends on the target, which depends on the travel time.
  for (int i = 0; i < 2; ++i) {
    const double dist = (target - wm.ball().pos).norm();
    int cycles = ballCyclesToTravel(dist, passSpeed(dist, sp), sp.ball_decay);
    if (cycles < 0) cycles = 30;
    target = receiver.pos + receiver.vel * ((1.0 - std::pow(type.player_decay, cycles)) / (1.0 - type.player_decay));
  }
  // Lead the receiver forwards (+x) when that spot is free: it meets the ball running.
  const double dist = (target - wm.ball().pos).norm();
  const Vec2 lead = target + Vec2(std::min(3.0, 0.15 * dist), 0.0);
  if (insidePitch(lead, 2.0) && nearestOpponentDistance(wm, lead) > 6.0 &&
      nearestOpponentDistance(wm, lead) > nearestOpponentDistance(wm, target))
    return lead;
  return target;
}

BodyCommand passToPoint(const WorldModel& wm, const Vec2& point, int max_kicks, const PassKick& kick) {
  const double dist = (point - wm.ball().pos).norm();
  return kickTo(wm, point, passSpeed(dist, wm.serverParam(), kick.end_speed), max_kicks);
}

BodyCommand passTo(const WorldModel& wm, const Player& receiver, int max_kicks, const PassKick& kick) {
  return passToPoint(wm, kick.lead ? leadPassTarget(wm, receiver) : receiver.pos, max_kicks, kick);
}

BodyCommand dribble(const WorldModel& wm, const Vec2& toward, const StaminaBudget& budget) {
  if (!wm.ballKickable()) return intercept(wm, budget);
  const Self& self = wm.self();
  AngleDeg heading = directionOf(toward - self.pos);
  // Bend away from a close opponent that stands in the way.
  const Player* nearest = nullptr;
  double nearest_dist = 6.0;
  for (const Player* o : wm.opponents()) {
    const double d = (o->pos - self.pos).norm();
    if (o->confidence(wm.cycle()) > 0.5 && d < nearest_dist) {
      nearest_dist = d;
      nearest = o;
    }
  }
  if (nearest) {
    const double off = (directionOf(nearest->pos - self.pos) - heading).degrees();
    if (std::fabs(off) < 60.0) heading += AngleDeg(off > 0.0 ? -35.0 : 35.0);
  }
  // A ball at 0.8 m/cycle covers ~2.3 m in three cycles: ahead of us, but ours to reach again.
  const Vec2 target = wm.ball().pos + polar(5.0, heading);
  return kickTo(wm, target, 0.8, 2);
}

Vec2 shootTarget(const WorldModel& wm) {
  const double goal_x = ServerParam::kPitchLength / 2;
  const double half_mouth = ServerParam().goal_width / 2 - 0.7;  // keep away from the posts
  const Player* keeper = nullptr;
  for (const Player* o : wm.opponents())
    if (o->goalie || (!keeper && (o->pos - Vec2(goal_x, 0)).norm() < 10.0)) keeper = o;
  if (!keeper) return Vec2(goal_x, 0.0);
  // The side of the goal the keeper covers least.
  const double y = keeper->pos.y() > 0.0 ? -half_mouth : half_mouth;
  return Vec2(goal_x, y);
}

BodyCommand shoot(const WorldModel& wm, const Vec2& target, int max_kicks) {
  return kickTo(wm, target, wm.serverParam().ball_speed_max, max_kicks);
}

}  // namespace pg::skills
