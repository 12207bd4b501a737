#include "scenario_behaviours.h"

#include "common/geom/angle.h"
#include "skills/skills.h"

namespace pg::live {
namespace {

// Turns on the spot at a steady rate, neck straight: every landmark set around the player in turn.
class StandAndTurn final : public Behaviour {
 public:
  CommandSet step(const WorldModel& wm) override {
    CommandSet c;
    if (wm.isPlayOn()) c.body = BodyCommand::turn(30.0);
    return c;
  }
};

// Stands and faces the ball, head on it.
class WatchBall final : public Behaviour {
 public:
  CommandSet step(const WorldModel& wm) override {
    if (!wm.isPlayOn()) return {};
    if (wm.ballConfidence() <= 0.0) return skills::withLook(wm, skills::searchBall(wm));
    const double off = angleBetween(directionOf(wm.ball().pos - wm.self().pos), wm.self().body);
    const BodyCommand body = off > 10.0 ? skills::turnBodyTo(wm, wm.ball().pos) : BodyCommand::none();
    return skills::withLook(wm, body);
  }
};

// Runs back and forth between two points at full speed (no stamina reserve, the runs are short).
class RunBetween final : public Behaviour {
 public:
  RunBetween(Vec2 a, Vec2 b) : a_(a), b_(b) {}
  CommandSet step(const WorldModel& wm) override {
    if (!wm.isPlayOn()) return {};
    const Vec2& target = to_b_ ? b_ : a_;
    if ((wm.self().pos - target).norm() < 1.5) to_b_ = !to_b_;
    const BodyCommand body = skills::dashTo(wm, to_b_ ? b_ : a_, 1.0, 100.0, skills::StaminaBudget::unlimited());
    return skills::withLook(wm, body);
  }

 private:
  Vec2 a_, b_;
  bool to_b_ = true;
};

// Goes for the ball and stops once it is kickable.
class InterceptBall final : public Behaviour {
 public:
  CommandSet step(const WorldModel& wm) override {
    if (!wm.isPlayOn()) return {};
    if (wm.ballConfidence() <= 0.0) return skills::withLook(wm, skills::searchBall(wm));
    if (wm.ballKickable()) return skills::withLook(wm, BodyCommand::none());
    return skills::withLook(wm, skills::intercept(wm, skills::StaminaBudget::unlimited()));
  }
};

// Kicks the ball (already at the feet) to a point: a pass that should arrive there, or a full-speed
// shot. Keeps kicking while the ball stays kickable (the planner's multi-kick), then only watches.
class KickToPoint final : public Behaviour {
 public:
  KickToPoint(Vec2 target, bool shot) : target_(target), shot_(shot) {}
  CommandSet step(const WorldModel& wm) override {
    if (!wm.isPlayOn()) return {};
    if (wm.ballKickable() && !done_) {
      kicked_ = true;
      CommandSet kick = skills::withLook(wm, shot_ ? skills::shoot(wm, target_) : skills::passToPoint(wm, target_));
      // As build/bin/player does: a kick is announced, so that a goalkeeper of ours knows who played it.
      if (kick.body.kind == BodyCommand::Kind::Kick) kick.say = std::string(kKickSay);
      return kick;
    }
    if (kicked_) done_ = true;  // the ball has left: one pass only
    return skills::withLook(wm, BodyCommand::none());
  }

 private:
  Vec2 target_;
  bool shot_;
  bool kicked_ = false;
  bool done_ = false;
};

// The goalkeeper: catch when the ball is catchable, otherwise get in its way.
class Goalie final : public Behaviour {
 public:
  CommandSet step(const WorldModel& wm) override {
    if (!wm.isPlayOn()) return {};
    if (auto catch_command = skills::goalieCatch(wm)) return skills::withLook(wm, *catch_command);
    if (wm.ballConfidence() <= 0.0) return skills::withLook(wm, skills::searchBall(wm));
    return skills::withLook(wm, skills::intercept(wm, skills::StaminaBudget::unlimited()));
  }
};

}  // namespace

std::unique_ptr<Behaviour> makeBehaviour(const ScenarioSettings& s) {
  if (s.name == "stand") return std::make_unique<StandAndTurn>();
  if (s.name == "watch") return std::make_unique<WatchBall>();
  if (s.name == "run") return std::make_unique<RunBetween>(s.point_a, s.point_b);
  if (s.name == "intercept") return std::make_unique<InterceptBall>();
  if (s.name == "pass") return std::make_unique<KickToPoint>(s.point_a, false);
  if (s.name == "shoot") return std::make_unique<KickToPoint>(s.point_a, true);
  if (s.name == "goalie") return std::make_unique<Goalie>();
  return nullptr;
}

}  // namespace pg::live
