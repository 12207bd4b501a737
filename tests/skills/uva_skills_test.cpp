// UvA Trilearn Base 2003's skills as our player runs them (base-team profiles uva2003*): the one-cycle
// kick and the goalkeeper's close intercept, whose backward dash is used only where the server's
// min_dash_power allows it (rcssserver 13: -100; 19: 0).
#include <gtest/gtest.h>

#include <cmath>

#include "skills/skills.h"
#include "skills/uva_move_to_pos.h"

namespace pg::skills {
namespace {

// We stand at (-10, 0) facing +x (the goalkeeper when asked), the ball seen at (dist, dir).
WorldModel sceneWithBall(double dist, double dir, double min_dash_power, bool goalie = true) {
  WorldModel wm("Alpha");
  wm.applyInit({false, Side::Left, goalie ? 1 : 7, PlayMode::PlayOn});
  wm.setGoalie(goalie);
  ServerParam sp;
  sp.min_dash_power = min_dash_power;
  wm.applyServerParam(sp);
  BodySense body;
  body.time = 1;
  body.stamina = 8000.0;
  body.effort = 1.0;
  wm.applyBodySense(body);
  VisualObservation see;
  see.time = 1;
  see.landmarks.push_back({0, 10.0, 0.0, 0.0, 0.0});  // (f c)
  see.lines.push_back({1, 62.5, 90.0});               // (l r) straight ahead
  see.ball = SeenBall{dist, dir, 0.0, 0.0, false};
  wm.applySee(see);
  return wm;
}

TEST(UvaSkills, TheGoalieDashesBackwardsOnlyWhenTheServerAllowsNegativeDashPower) {
  // The ball 1.5 m straight behind: a backward dash of -100 brings us 0.6 m nearer, within the
  // catch reach (1.2 m), where the server takes negative power.
  const WorldModel era13 = sceneWithBall(1.5, 180.0, -100.0);
  const auto back = uvaGoalieInterceptClose(era13);
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->kind, BodyCommand::Kind::Dash);
  EXPECT_DOUBLE_EQ(back->power, -100.0);
  EXPECT_DOUBLE_EQ(back->dir, 0.0);
  // rcssserver 19 (min_dash_power 0) would clip that dash to nothing: no dash is sent, the ordinary
  // intercept (turn, then run) takes over.
  const WorldModel era19 = sceneWithBall(1.5, 180.0, 0.0);
  EXPECT_FALSE(uvaGoalieInterceptClose(era19).has_value());
  const BodyCommand fallback = intercept(era19);
  EXPECT_FALSE(fallback.kind == BodyCommand::Kind::Dash && fallback.power < 0.0);
  // A ball ahead on the body line: a forward dash in both eras, never below min_dash_power.
  for (double min_power : {-100.0, 0.0}) {
    const auto ahead = uvaGoalieInterceptClose(sceneWithBall(1.6, 0.0, min_power));
    ASSERT_TRUE(ahead.has_value()) << min_power;
    EXPECT_GT(ahead->power, 0.0);
    EXPECT_LE(ahead->power, 100.0);
  }
  // Too far for one dash: nothing.
  EXPECT_FALSE(uvaGoalieInterceptClose(sceneWithBall(5.0, 180.0, -100.0)).has_value());
}

TEST(UvaSkills, AShotAtFullSpeedIsOneFullPowerKickWhenTheBallLiesWell) {
  // The ball 0.5 m ahead, at rest; the target far: beyond ball_speed_max, so a full-power kick along
  // the line (UvA's accelerateBallToVelocity), the ball leaving at about 2.4 m/cycle.
  const WorldModel wm = sceneWithBall(0.5, 0.0, 0.0, false);
  const Vec2 target(52.5, 5.608);
  const BodyCommand k = uvaKickTo(wm, target, wm.serverParam().ball_speed_max);
  ASSERT_EQ(k.kind, BodyCommand::Kind::Kick);
  EXPECT_DOUBLE_EQ(k.power, 100.0);
  const double wanted = directionOf(target - wm.ball().pos).degrees();
  EXPECT_NEAR(k.dir, wanted - wm.self().body.degrees(), 0.5);
  // A ball at the edge of the kickable area behind us kicks too weakly at full power (below
  // 0.9 * ball_accel_max): UvA first stops it or lays it in front of the body, a weaker kick.
  const WorldModel badly = sceneWithBall(0.95, 170.0, 0.0, false);
  const BodyCommand first = uvaKickTo(badly, target, badly.serverParam().ball_speed_max);
  ASSERT_EQ(first.kind, BodyCommand::Kind::Kick);
  EXPECT_LT(first.power, 100.0);
  // A short pass that one kick reaches: the exact power for the velocity that arrives at 1.7.
  const BodyCommand pass = uvaKickTo(wm, Vec2(0.0, 0.0), 1.7);
  ASSERT_EQ(pass.kind, BodyCommand::Kind::Kick);
  EXPECT_LT(pass.power, 100.0);
  EXPECT_GT(pass.power, 30.0);
  // Not kickable: nothing.
  EXPECT_TRUE(uvaKickTo(sceneWithBall(3.0, 0.0, 0.0, false), target, 3.0).empty());
}

// We stand at `at` facing +x, no player type but the default, the ball seen at (dist, dir) moving
// by (dist_chg, dir_chg); an opponent seen at (opp_dist, opp_dir) when opp_dist > 0.
WorldModel fieldPlayerScene(const Vec2& at, double dist, double dir, double dist_chg, double dir_chg,
                            double opp_dist = 0.0, double opp_dir = 0.0, double stamina = 8000.0) {
  WorldModel wm("Alpha");
  wm.applyInit({false, Side::Left, 7, PlayMode::PlayOn});
  wm.applyServerParam(ServerParam{});
  BodySense body;
  body.time = 1;
  body.stamina = stamina;
  body.effort = 1.0;
  wm.applyBodySense(body);
  VisualObservation see;
  see.time = 1;
  const Vec2 to_centre = Vec2(0, 0) - at;
  see.landmarks.push_back({0, to_centre.norm(), directionOf(to_centre).degrees(), 0.0, 0.0});  // (f c)
  see.lines.push_back({1, 52.5 - at.x(), 90.0});                                              // (l r) ahead
  see.ball = SeenBall{dist, dir, dist_chg, dir_chg, false};
  if (opp_dist > 0.0) {
    SeenPlayer p;
    p.team = "Beta";
    p.unum = 9;
    p.dist = opp_dist;
    p.dir = opp_dir;
    p.dist_chg = 0.0;
    p.dir_chg = 0.0;
    p.body_dir = 180.0;
    p.head_dir = 180.0;
    see.players.push_back(p);
  }
  wm.applySee(see);
  return wm;
}

TEST(UvaSkills, TheInterceptDashesAlongTheBodyUnlessTheBodyLineMissesThePointByTwoKickableDistances) {
  // A ball at rest 12 m away, 9.5 deg off the body: the body line passes 2.0 m from it, within
  // 2 * 1.085 m (UvA's ratio for 10-20 m): UvA dashes straight on (predictCommandTurnTowards does not
  // turn), at full power since it is far. Our own intercept (passgrad) dashes sideways at it instead.
  const WorldModel near_line = fieldPlayerScene(Vec2(-10, 0), 12.0, 9.5, 0.0, 0.0);
  const BodyCommand uva = uvaIntercept(near_line);
  ASSERT_EQ(uva.kind, BodyCommand::Kind::Dash);
  EXPECT_DOUBLE_EQ(uva.dir, 0.0);
  EXPECT_DOUBLE_EQ(uva.power, 100.0);
  const BodyCommand ours = intercept(near_line);
  ASSERT_EQ(ours.kind, BodyCommand::Kind::Dash);
  EXPECT_GT(std::fabs(ours.dir), 5.0);
  // 15 deg off: the line misses it by 3.1 m > 2.17 m: a turn towards it first.
  const BodyCommand off = uvaIntercept(fieldPlayerScene(Vec2(-10, 0), 12.0, 15.0, 0.0, 0.0));
  ASSERT_EQ(off.kind, BodyCommand::Kind::Turn);
  EXPECT_GT(off.power, 10.0);
  // deMeer5's tired chase: every dash at 30 * recovery.
  const BodyCommand tired = uvaIntercept(near_line, true, 30.0);
  ASSERT_EQ(tired.kind, BodyCommand::Kind::Dash);
  EXPECT_DOUBLE_EQ(tired.power, 30.0);
}

TEST(UvaSkills, ABallThatComesIntoReachIsAwaitedTurnedToTheKickHeadingUnlessAnOpponentIsClose) {
  // Up front at (40, 10), facing +x: the ball 1.6 m ahead rolls at us at 0.9 m/cycle and will be
  // 0.7 m away next cycle without our moving (within 0.8 * 1.085 m). UvA's interceptClose turns the
  // body towards the opponent goal (-38.7 deg) and lets it come: the ball arrives beside the body.
  const WorldModel up_front = fieldPlayerScene(Vec2(40, 10), 1.6, 0.0, -0.9, 0.0);
  const BodyCommand turn = uvaIntercept(up_front);
  ASSERT_EQ(turn.kind, BodyCommand::Kind::Turn);
  EXPECT_NEAR(turn.power, directionOf(Vec2(52.5, 0) - up_front.self().pos).degrees(), 3.0);
  // At (-10, 0) the heading wanted is +x, which we have: a turn by about nothing, no dash.
  const BodyCommand wait = uvaIntercept(fieldPlayerScene(Vec2(-10, 0), 1.6, 0.0, -0.9, 0.0));
  ASSERT_EQ(wait.kind, BodyCommand::Kind::Turn);
  EXPECT_LT(std::fabs(wait.power), 1.0);
  // An opponent 2 m away: one dash that takes the ball's next position into reach.
  const BodyCommand dash = uvaIntercept(fieldPlayerScene(Vec2(40, 10), 1.6, 0.0, -0.9, 0.0, 2.0, 30.0));
  ASSERT_EQ(dash.kind, BodyCommand::Kind::Dash);
  EXPECT_GT(dash.power, 0.0);
  // The goalkeeper's variant has no such close part (its own interceptCloseGoalie comes first).
  EXPECT_NE(uvaIntercept(up_front, false).kind, BodyCommand::Kind::Turn);
}


TEST(UvaSkills, TheInterceptRemembersItsPointAndRunsForTheRememberedOne) {
  // The ball 10 m ahead, 3.4 deg off the body, rolling at us at 1.2 m/cycle: UvA's first reachable
  // point some cycles ahead. The intercept stores the point it chose and when.
  const WorldModel wm = fieldPlayerScene(Vec2(-10, 0), 10.0, 3.4, -1.2, 0.0);
  const UvaInterceptChoice fresh =
      chooseUvaInterceptionPoint(wm.self(), wm.serverParam(), wm.ball().pos, wm.ball().vel, std::nullopt);
  ASSERT_GT(fresh.first, 2);
  UvaInterceptMemory memory;
  const BodyCommand first = uvaIntercept(wm, true, 100.0, &memory);
  ASSERT_TRUE(memory.point.has_value());
  EXPECT_LT((*memory.point - fresh.point).norm(), 1e-9);
  EXPECT_EQ(memory.when, wm.time());
  EXPECT_EQ(first.kind, uvaMoveToPos(wm.self(), wm.serverParam(), fresh.point, fresh.cycles).kind);
  // Remembered from the cycle before: a point the ball reaches three cycles later, which qualifies as
  // UvA's old point; the run is planned to arrive then, so the dash is the power for those cycles.
  const Vec2 later = wm.ballPositionIn(fresh.first + 3);
  UvaInterceptMemory kept{later, GameTime{wm.cycle() - 1, 0}};
  const UvaInterceptChoice old =
      chooseUvaInterceptionPoint(wm.self(), wm.serverParam(), wm.ball().pos, wm.ball().vel, later);
  ASSERT_EQ(old.cycles, fresh.first + 3);
  const BodyCommand toward_old = uvaIntercept(wm, true, 100.0, &kept);
  const BodyCommand expected = uvaMoveToPos(wm.self(), wm.serverParam(), old.point, old.cycles);
  EXPECT_EQ(toward_old.kind, expected.kind);
  EXPECT_DOUBLE_EQ(toward_old.power, expected.power);
  EXPECT_LT((*kept.point - old.point).norm(), 1e-9);
  // The same memory three cycles old is forgotten: the first point again.
  UvaInterceptMemory stale{later, GameTime{wm.cycle() - 3, 0}};
  uvaIntercept(wm, true, 100.0, &stale);
  EXPECT_LT((*stale.point - fresh.point).norm(), 1e-9);
}

}  // namespace
}  // namespace pg::skills
