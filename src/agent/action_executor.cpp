#include "agent/action_executor.h"

namespace pg {
namespace {

// Face the ball when off by more than a few degrees; otherwise do nothing with the body.
BodyCommand faceBall(const WorldModel& wm) {
  const AngleDeg to_ball = directionOf(wm.ball().pos - wm.self().pos);
  if (angleBetween(to_ball, wm.self().body) < 10.0) return BodyCommand::none();
  return skills::turnBodyTo(wm, wm.ball().pos);
}

struct Executor {
  const WorldModel& wm;
  const ExecutionSettings& settings;

  skills::StaminaBudget positioning() const { return {settings.positioning_reserve}; }
  skills::StaminaBudget chase() const { return {settings.chase_reserve}; }

  BodyCommand operator()(const intent::Teleport& t) const { return skills::moveBeforeKickOff(t.pos); }
  BodyCommand operator()(const intent::FaceBall&) const { return faceBall(wm); }
  BodyCommand operator()(const intent::SearchBall&) const { return skills::searchBall(wm); }
  BodyCommand operator()(const intent::InterceptBall& i) const {
    return skills::intercept(wm, i.urgent ? skills::StaminaBudget::unlimited() : chase());
  }
  BodyCommand operator()(const intent::Pass& p) const {
    if (p.receiver_unum > 0)
      if (const Player* mate = wm.teammate(p.receiver_unum))
        return skills::passTo(wm, *mate, settings.max_kicks, settings.pass);
    return skills::passToPoint(wm, p.target, settings.max_kicks, settings.pass);
  }
  BodyCommand operator()(const intent::Dribble& d) const { return skills::dribble(wm, d.toward, positioning()); }
  BodyCommand operator()(const intent::Shoot& s) const { return skills::shoot(wm, s.target, settings.max_kicks); }
  BodyCommand operator()(const intent::Catch&) const {
    if (auto c = skills::goalieCatch(wm)) return *c;
    return skills::intercept(wm, chase());
  }
  BodyCommand operator()(const intent::Clear& c) const { return skills::goalieKickOut(wm, c.target, settings.max_kicks); }
  BodyCommand operator()(const intent::GoTo& g) const {
    BodyCommand cmd = skills::dashTo(wm, g.pos, g.tolerance, g.max_power, positioning());
    return cmd.empty() ? faceBall(wm) : cmd;
  }
};

}  // namespace

BodyCommand bodyCommandFor(const Intent& intent, const WorldModel& wm, const ExecutionSettings& settings) {
  return std::visit(Executor{wm, settings}, intent);
}

CommandSet commandsFor(const Intent& intent, const WorldModel& wm, const ExecutionSettings& settings) {
  return skills::withLook(wm, bodyCommandFor(intent, wm, settings));
}

}  // namespace pg
