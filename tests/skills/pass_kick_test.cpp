// How a pass is kicked under the two base-team profiles: UvA's directPass (to where the receiver is,
// arriving at pass_end_speed 1.7) and ours (led, arriving at 1.0).
#include <gtest/gtest.h>

#include "skills/skills.h"

namespace pg::skills {
namespace {

WorldModel sceneWithReceiver() {
  WorldModel wm("Alpha");
  wm.applyInit({false, Side::Left, 7, PlayMode::PlayOn});
  BodySense body;
  body.time = 1;
  wm.applyBodySense(body);
  VisualObservation see;
  see.time = 1;
  see.landmarks.push_back({0, 10.0, 0.0, 0.0, 0.0});  // (f c): we stand at (-10, 0) facing +x
  see.lines.push_back({1, 62.5, 90.0});
  see.ball = SeenBall{0.6, 0.0, 0.0, 0.0, false};
  SeenPlayer mate;
  mate.team = "Alpha";
  mate.unum = 8;
  mate.dist = 20.0;
  mate.dir = 30.0;
  mate.dist_chg = 0.0;
  mate.dir_chg = 2.0;  // moving: a led pass aims ahead of it
  mate.body_dir = 0.0;
  mate.head_dir = 0.0;
  see.players.push_back(mate);
  wm.applySee(see);
  return wm;
}

TEST(PassKick, EndSpeedIsTheBallsSpeedAtTheReceiver) {
  const ServerParam sp;
  for (const double end_speed : {1.0, 1.7}) {
    const double v0 = passSpeed(20.0, sp, end_speed);
    EXPECT_NEAR(v0, end_speed + 20.0 * (1.0 - sp.ball_decay), 1e-9);
    double travelled = 0.0, v = v0;
    while (travelled + v < 20.0) {
      travelled += v;
      v *= sp.ball_decay;
    }
    // The speed when the ball covers the last step to 20 m is within one decay step of the end speed.
    EXPECT_GT(v, end_speed);
    EXPECT_LT(v * sp.ball_decay, end_speed + 1e-9);
  }
}

TEST(PassKick, DirectPassGoesToTheReceiverNowAndFaster) {
  const WorldModel wm = sceneWithReceiver();
  ASSERT_TRUE(wm.ballKickable());
  const Player* mate = wm.teammate(8);
  ASSERT_NE(mate, nullptr);
  const double dist = (mate->pos - wm.ball().pos).norm();
  const BodyCommand direct = passTo(wm, *mate, 3, PassKick{1.7, false});
  EXPECT_EQ(direct.toWire(), kickTo(wm, mate->pos, passSpeed(dist, wm.serverParam(), 1.7)).toWire());
  const Vec2 led = leadPassTarget(wm, *mate);
  ASSERT_GT((led - mate->pos).norm(), 0.5);  // the receiver moves, so the two aims differ
  const BodyCommand ours = passTo(wm, *mate);
  EXPECT_EQ(ours.toWire(), kickTo(wm, led, passSpeed((led - wm.ball().pos).norm(), wm.serverParam(), 1.0)).toWire());
  EXPECT_NE(direct.toWire(), ours.toWire());
  // The faster pass plans a faster ball.
  const KickPlan fast = planKick(wm, mate->pos, passSpeed(dist, wm.serverParam(), 1.7));
  const KickPlan slow = planKick(wm, mate->pos, passSpeed(dist, wm.serverParam(), 1.0));
  EXPECT_GT(fast.final_vel.norm(), slow.final_vel.norm() + 0.5);
}

}  // namespace
}  // namespace pg::skills
