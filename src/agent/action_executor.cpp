#include "agent/action_executor.h"

namespace pg {
namespace {

// Face a point when off by more than `tolerance` degrees; otherwise do nothing with the body.
BodyCommand facePoint(const WorldModel& wm, const Vec2& point, double tolerance) {
  const AngleDeg to_point = directionOf(point - wm.self().pos);
  if (angleBetween(to_point, wm.self().body) < tolerance) return BodyCommand::none();
  return skills::turnBodyTo(wm, point);
}

BodyCommand faceBall(const WorldModel& wm, double tolerance = 10.0) { return facePoint(wm, wm.ball().pos, tolerance); }

struct Executor {
  const WorldModel& wm;
  const ExecutionSettings& settings;
  skills::UvaInterceptMemory* intercept_memory;

  skills::StaminaBudget positioning() const { return {settings.positioning_reserve}; }
  skills::StaminaBudget chase() const { return {settings.chase_reserve}; }

  BodyCommand operator()(const intent::Teleport& t) const { return skills::moveBeforeKickOff(t.pos); }
  BodyCommand operator()(const intent::FaceBall& f) const { return faceBall(wm, f.tolerance); }
  BodyCommand operator()(const intent::TurnTo& t) const { return facePoint(wm, t.point, t.tolerance); }
  BodyCommand operator()(const intent::SearchBall&) const { return skills::searchBall(wm); }
  BodyCommand operator()(const intent::InterceptBall& i) const {
    if (i.goalie_close)
      if (auto close = skills::uvaGoalieInterceptClose(wm)) return *close;
    // UvA's goalkeeper has its own close intercept (above) instead of interceptClose.
    if (settings.uva_intercept) return skills::uvaIntercept(wm, !i.goalie_close, i.max_power, intercept_memory);
    return skills::intercept(wm, i.urgent ? skills::StaminaBudget::unlimited() : chase(), i.max_power);
  }
  BodyCommand operator()(const intent::Pass& p) const {
    const Player* mate = p.receiver_unum > 0 ? wm.teammate(p.receiver_unum) : nullptr;
    // UvA's directPass: kickTo(the receiver's position, pass_end_speed).
    if (settings.uva_kick) return skills::uvaKickTo(wm, mate ? mate->pos : p.target, settings.pass.end_speed);
    if (mate) return skills::passTo(wm, *mate, settings.max_kicks, settings.pass);
    return skills::passToPoint(wm, p.target, settings.max_kicks, settings.pass);
  }
  BodyCommand operator()(const intent::Dribble& d) const { return skills::dribble(wm, d.toward, positioning()); }
  BodyCommand operator()(const intent::Shoot& s) const {
    if (settings.uva_kick) return skills::uvaKickTo(wm, s.target, wm.serverParam().ball_speed_max);
    return skills::shoot(wm, s.target, settings.max_kicks);
  }
  BodyCommand operator()(const intent::Catch&) const {
    if (auto c = skills::goalieCatch(wm)) return *c;
    return skills::intercept(wm, chase());
  }
  BodyCommand operator()(const intent::Clear& c) const {
    const double end_speed = c.end_speed < 0.0 ? wm.serverParam().ball_speed_max : c.end_speed;
    if (settings.uva_kick) return skills::uvaKickTo(wm, c.target, end_speed);
    return c.end_speed < 0.0 ? skills::goalieKickOut(wm, c.target, settings.max_kicks)
                             : skills::passToPoint(wm, c.target, settings.max_kicks, skills::PassKick{end_speed, false});
  }
  BodyCommand operator()(const intent::GoTo& g) const {
    BodyCommand cmd = skills::dashTo(wm, g.pos, g.tolerance, g.max_power, positioning(), g.turn_angle);
    return cmd.empty() ? faceBall(wm) : cmd;
  }
};

}  // namespace

BodyCommand bodyCommandFor(const Intent& intent, const WorldModel& wm, const ExecutionSettings& settings,
                           skills::UvaInterceptMemory* intercept_memory) {
  return std::visit(Executor{wm, settings, intercept_memory}, intent);
}

CommandSet commandsFor(const Intent& intent, const WorldModel& wm, const ExecutionSettings& settings,
                       skills::UvaInterceptMemory* intercept_memory) {
  const BodyCommand body = bodyCommandFor(intent, wm, settings, intercept_memory);
  if (!settings.uva_look) return skills::withLook(wm, body);
  // UvA: alignNeckWithBody while searching the ball and when set up before kick-off, else the head
  // follows the ball (Player::deMeer5, BasicPlayer::turnNeckToObject).
  const bool align = std::holds_alternative<intent::SearchBall>(intent) || wm.canMove();
  CommandSet set;
  set.body = body;
  set.turn_neck = skills::uvaLookAtBall(wm, body, align).turn_neck;
  return set;
}

}  // namespace pg
