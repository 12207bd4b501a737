#include "skills/skills.h"

#include <gtest/gtest.h>

#include <cmath>

namespace pg::skills {
namespace {

// A world in which we stand at (-10, 0) facing +x (one flag and the right line in view), with the
// ball and the given players seen at (dist, dir).
struct Scene {
  WorldModel wm{"Alpha"};
  VisualObservation see;

  explicit Scene(PlayMode mode = PlayMode::PlayOn, bool goalie = false, double stamina = 8000.0) {
    wm.applyInit({false, Side::Left, goalie ? 1 : 7, mode});
    wm.setGoalie(goalie);
    BodySense body;
    body.time = 1;
    body.stamina = stamina;
    body.effort = 1.0;
    wm.applyBodySense(body);
    see.time = 1;
    see.landmarks.push_back({0, 10.0, 0.0, 0.0, 0.0});  // (f c)
    see.lines.push_back({1, 62.5, 90.0});               // (l r) straight ahead
  }
  // Places us elsewhere: the landmark (f c) seen at the right distance and direction, head 0.
  void standAt(const Vec2& p) {
    const Vec2 d = Vec2(0, 0) - p;
    see.landmarks[0] = {0, d.norm(), directionOf(d).degrees(), 0.0, 0.0};
    see.lines[0] = {1, 52.5 - p.x(), 90.0};
  }
  void ball(double dist, double dir, double dist_chg = 0.0, double dir_chg = 0.0) {
    see.ball = SeenBall{dist, dir, dist_chg, dir_chg, false};
  }
  void player(const std::string& team, int unum, double dist, double dir) {
    SeenPlayer p;
    p.team = team;
    p.unum = unum;
    p.dist = dist;
    p.dir = dir;
    p.dist_chg = 0.0;
    p.dir_chg = 0.0;
    p.body_dir = 0.0;
    p.head_dir = 0.0;
    see.players.push_back(p);
  }
  const WorldModel& done() {
    wm.applySee(see);
    return wm;
  }
};

TEST(Skills, PassSpeedArrivesSlowEnough) {
  const ServerParam sp;
  const double v0 = passSpeed(20.0, sp);
  EXPECT_GT(v0, 1.0);
  EXPECT_LE(v0, sp.ball_speed_max);
  // Simulate the ball until it has covered 20 m.
  double travelled = 0.0, speed = v0;
  int cycles = 0;
  while (travelled < 20.0 && cycles < 100) {
    travelled += speed;
    speed *= sp.ball_decay;
    ++cycles;
  }
  EXPECT_GE(travelled, 20.0);
  EXPECT_LE(speed, 1.0 + 1e-9);  // slow enough to be controlled
  EXPECT_GT(speed, 0.6);          // but not dying on the way
  EXPECT_LE(cycles, 15);
  EXPECT_DOUBLE_EQ(passSpeed(45.0, sp), sp.ball_speed_max);  // a long pass is simply as fast as possible
}

TEST(Skills, TurnMomentCompensatesInertia) {
  Self self;
  const ServerParam sp;
  self.vel = Vec2(0.5, 0.0);
  EXPECT_NEAR(turnMomentFor(30.0, self, sp), 30.0 * 3.5, 1e-9);
  EXPECT_DOUBLE_EQ(turnMomentFor(120.0, self, sp), 180.0);
  self.vel = Vec2::Zero();
  EXPECT_DOUBLE_EQ(turnMomentFor(-45.0, self, sp), -45.0);
}

TEST(Skills, DashKeepsAStaminaReserve) {
  Self self;
  self.stamina = 3000.0;
  EXPECT_DOUBLE_EQ(dashPowerWithinBudget(self, 100.0, {}), 100.0);
  self.stamina = 2650.0;
  EXPECT_DOUBLE_EQ(dashPowerWithinBudget(self, 100.0, {}), 50.0);
  self.stamina = 2000.0;
  EXPECT_DOUBLE_EQ(dashPowerWithinBudget(self, 100.0, {}), 0.0);
  EXPECT_DOUBLE_EQ(dashPowerWithinBudget(self, 100.0, StaminaBudget::unlimited()), 100.0);
}

TEST(Skills, DashToTurnsOrDashes) {
  Scene scene;
  const WorldModel& wm = scene.done();
  EXPECT_EQ(dashTo(wm, Vec2(0, 0)).kind, BodyCommand::Kind::Dash);
  EXPECT_DOUBLE_EQ(dashTo(wm, Vec2(0, 0)).power, 100.0);
  const BodyCommand back = dashTo(wm, Vec2(-20, 0));
  EXPECT_EQ(back.kind, BodyCommand::Kind::Turn);
  EXPECT_NEAR(std::fabs(back.power), 180.0, 1e-9);
  EXPECT_TRUE(dashTo(wm, Vec2(-10.2, 0.1)).empty());
  // Close to the target the dash is gentler: no overshoot (0.4 m needs 0.4 / 0.006 = 66.7 power).
  EXPECT_NEAR(dashTo(wm, Vec2(-9.6, 0), 0.1).power, 0.4 / 0.006, 1e-6);
  const BodyCommand turn = turnBodyTo(wm, Vec2(-10, 10));
  EXPECT_NEAR(turn.power, 90.0, 1e-6);
  Scene tired(PlayMode::PlayOn, false, 2500.0);
  EXPECT_TRUE(dashTo(tired.done(), Vec2(0, 0)).empty());
}

TEST(Skills, MoveBeforeKickOffStaysInOurHalf) {
  EXPECT_EQ(moveBeforeKickOff(Vec2(-20, 5)).target, Vec2(-20, 5));
  EXPECT_LT(moveBeforeKickOff(Vec2(10, 5)).target.x(), 0.0);
  EXPECT_EQ(moveBeforeKickOff(Vec2(10, 5)).kind, BodyCommand::Kind::Move);
}

TEST(Skills, KickPassAndShootWhenKickable) {
  Scene scene;
  scene.ball(0.6, 0.0);
  scene.player("Alpha", 8, 20.0, 30.0);
  scene.player("Beta", 2, 30.0, -20.0);
  const WorldModel& wm = scene.done();
  ASSERT_TRUE(wm.ballKickable());
  const BodyCommand kick = kickTo(wm, Vec2(20, 0), 2.0);
  EXPECT_EQ(kick.kind, BodyCommand::Kind::Kick);
  EXPECT_NEAR(kick.dir, 0.0, 1.0);
  const Player* mate = wm.teammate(8);
  ASSERT_NE(mate, nullptr);
  const BodyCommand pass = passTo(wm, *mate);
  ASSERT_EQ(pass.kind, BodyCommand::Kind::Kick);
  EXPECT_GT(pass.power, 0.0);
  // The pass goes roughly towards the receiver (a lead of a few metres at most).
  const double to_mate = (directionOf(mate->pos - wm.ball().pos) - wm.self().body).degrees();
  EXPECT_NEAR(pass.dir, to_mate, 12.0);
  const KickPlan slow = planKick(wm, Vec2(20, 0), 1.0);
  ASSERT_EQ(slow.steps.size(), 1u);  // a gentle kick leaves at once
  EXPECT_NEAR(slow.final_vel.norm(), 1.0, 0.05);
  const BodyCommand shot = shoot(wm, shootTarget(wm));
  // The first kick of a shot may only set the ball up for the next one; the planned end speed counts.
  EXPECT_EQ(shot.kind, BodyCommand::Kind::Kick);
  KickState state{wm.ball().rel_pos, wm.ball().vel, wm.self().vel, wm.self().body};
  const Vec2 aim = (shootTarget(wm) - wm.ball().pos).normalized() * 3.0;
  const KickPlan plan = KickPlanner(wm.serverParam(), wm.self().type).plan(state, aim);
  EXPECT_NEAR(plan.steps.front().power, shot.power, 1e-9);
  EXPECT_GE(plan.final_vel.norm(), 2.5);
  // Dribble kicks gently.
  const BodyCommand dribble_kick = dribble(wm, Vec2(52.5, 0));
  ASSERT_EQ(dribble_kick.kind, BodyCommand::Kind::Kick);
  EXPECT_LT(dribble_kick.power, 60.0);
}

TEST(Skills, NoKickWhenTheBallIsFar) {
  Scene scene;
  scene.ball(8.0, 20.0);
  const WorldModel& wm = scene.done();
  EXPECT_TRUE(kickTo(wm, Vec2(20, 0), 2.0).empty());
  const BodyCommand go = intercept(wm);
  EXPECT_FALSE(go.empty());
  // Ball 20 degrees off: turn first (beyond the 15 degree sideways-dash allowance) or dash sideways.
  EXPECT_TRUE(go.kind == BodyCommand::Kind::Turn || go.kind == BodyCommand::Kind::Dash);
  EXPECT_NE(dribble(wm, Vec2(52.5, 0)).kind, BodyCommand::Kind::Kick);
}

TEST(Skills, InterceptAMovingBallAheadOfIt) {
  Scene scene;
  // Ball 10 m straight ahead coming towards us at 1 m/cycle: we only need to wait or step forward.
  scene.ball(10.0, 0.0, -1.0, 0.0);
  const WorldModel& wm = scene.done();
  const InterceptResult r = wm.selfIntercept();
  ASSERT_GE(r.cycles, 0);
  EXPECT_LE(r.cycles, 7);
  const BodyCommand go = intercept(wm);
  EXPECT_NE(go.kind, BodyCommand::Kind::Kick);
  if (go.kind == BodyCommand::Kind::Dash) {
    EXPECT_NEAR(go.dir, 0.0, 1.0);
  }
}

TEST(Skills, GoalieCatchesInThePenaltyArea) {
  Scene keeper(PlayMode::PlayOn, true);
  keeper.standAt(Vec2(-48, 0));
  keeper.ball(1.0, 30.0);
  const WorldModel& wm = keeper.done();
  const auto c = goalieCatch(wm);
  ASSERT_TRUE(c.has_value());
  EXPECT_EQ(c->kind, BodyCommand::Kind::Catch);
  EXPECT_NEAR(c->dir, 30.0, 2.0);
  // A ball 1.25 m away (beyond the 1.2 m length) is caught near a corner of the rectangle.
  Scene corner(PlayMode::PlayOn, true);
  corner.standAt(Vec2(-48, 0));
  corner.ball(1.25, 30.0);
  const auto cc = goalieCatch(corner.done());
  ASSERT_TRUE(cc.has_value());
  const double off = (30.0 - cc->dir) * kRadPerDeg;
  EXPECT_LE(1.25 * std::cos(off), 1.2 + 1e-6);          // within the length
  EXPECT_LE(std::fabs(1.25 * std::sin(off)), 0.5 + 1e-6);  // and the half width
  // A field player, or the ball outside the area, or not play on: no catch.
  Scene field(PlayMode::PlayOn, false);
  field.standAt(Vec2(-48, 0));
  field.ball(1.0, 30.0);
  EXPECT_FALSE(goalieCatch(field.done()).has_value());
  Scene outside(PlayMode::PlayOn, true);
  outside.ball(1.0, 30.0);
  EXPECT_FALSE(goalieCatch(outside.done()).has_value());
  Scene kickoff(PlayMode::KickOffLeft, true);
  kickoff.standAt(Vec2(-48, 0));
  kickoff.ball(1.0, 30.0);
  EXPECT_FALSE(goalieCatch(kickoff.done()).has_value());
  // Kick-out: a full-power kick when the ball is at the feet.
  Scene holding(PlayMode::FreeKickLeft, true);
  holding.standAt(Vec2(-48, 0));
  holding.ball(0.5, 0.0);
  EXPECT_EQ(goalieKickOut(holding.done(), Vec2(0, 20)).kind, BodyCommand::Kind::Kick);
}

TEST(Skills, LookKeepsTheHeadOnTheBall) {
  Scene scene;
  scene.ball(5.0, 50.0);
  const WorldModel& wm = scene.done();
  const LookCommands look = lookAtBallAndPlay(wm, BodyCommand::none());
  ASSERT_TRUE(look.turn_neck.has_value());
  EXPECT_NEAR(*look.turn_neck, 50.0, 1.0);
  // After a 30 degree body turn (standing), the neck needs only 20 more.
  const LookCommands after_turn = lookAtBallAndPlay(wm, BodyCommand::turn(30.0));
  ASSERT_TRUE(after_turn.turn_neck.has_value());
  EXPECT_NEAR(*after_turn.turn_neck, 20.0, 1.0);
  // Ball behind: the neck stops at its limit.
  Scene behind;
  behind.ball(5.0, 170.0);
  const LookCommands limit = lookAtBallAndPlay(behind.done(), BodyCommand::none());
  ASSERT_TRUE(limit.turn_neck.has_value());
  EXPECT_DOUBLE_EQ(*limit.turn_neck, 90.0);
  // A close ball in front: narrow view.
  Scene close;
  close.ball(3.0, 5.0);
  EXPECT_EQ(lookAtBallAndPlay(close.done(), BodyCommand::none()).change_view, ViewWidth::Narrow);
  // Ball still at our feet: look at the play ahead (forward +- 40 degrees), not at the ball.
  Scene feet;
  feet.ball(0.6, 80.0);
  const LookCommands ahead = lookAtBallAndPlay(feet.done(), BodyCommand::none());
  ASSERT_TRUE(ahead.turn_neck.has_value());
  EXPECT_NEAR(std::fabs(*ahead.turn_neck), 40.0, 1.0);
  // No ball: search by turning, and a wide view.
  Scene lost;
  const WorldModel& lost_wm = lost.done();
  EXPECT_EQ(searchBall(lost_wm).kind, BodyCommand::Kind::Turn);
  EXPECT_EQ(lookAtBallAndPlay(lost_wm, BodyCommand::none()).change_view, ViewWidth::Wide);
  const CommandSet set = withLook(wm, BodyCommand::dash(50));
  EXPECT_EQ(set.toWire().substr(0, 10), "(dash 50 0");
}

}  // namespace
}  // namespace pg::skills
