#include <gtest/gtest.h>

#include "formations/strategic_position.h"

namespace pg {
namespace {

FormationSet makeSet() {
  std::vector<Role> roles(3);
  roles[0] = Role{"back", RoleKind::Defender, Vec2(0.5, 0.25), -44.0, 5.0, true};
  roles[1] = Role{"mid", RoleKind::Midfielder, Vec2(0.5, 0.4), -30.0, 30.0, false};
  roles[2] = Role{"fwd", RoleKind::Forward, Vec2(0.6, 0.3), -10.0, 42.0, false};
  Formation play;
  play.name = "play";
  for (int i = 0; i < kTeamSize; ++i) {
    play.home[i] = Vec2(-10.0, 0.0);
    play.role[i] = 1;
  }
  play.home[1] = Vec2(-30.0, -5.0);
  play.role[1] = 0;  // player 2: defender
  play.home[9] = Vec2(5.0, 10.0);
  play.role[9] = 2;  // player 10: forward
  return FormationSet(roles, play, play);
}

TEST(StrategicPosition, AttractionShiftsHomeTowardsTheBall) {
  const auto set = makeSet();
  const Vec2 p = strategicPosition(set.play(), set, 7, Vec2(20.0, -10.0), 52.5);
  EXPECT_DOUBLE_EQ(p.x(), -10.0 + 0.5 * 20.0);
  EXPECT_DOUBLE_EQ(p.y(), 0.0 + 0.4 * -10.0);
}

TEST(StrategicPosition, RoleBandClampsX) {
  const auto set = makeSet();
  // Defender: home -30 + 0.5 * -40 = -50 -> min_x -44.
  EXPECT_DOUBLE_EQ(strategicPosition(set.play(), set, 2, Vec2(-40.0, 0.0), 52.5).x(), -44.0);
  // Forward: 5 + 0.6 * 50 = 35 inside; with the ball at 52: 36.2; the band max is 42, field 51.5.
  EXPECT_DOUBLE_EQ(strategicPosition(set.play(), set, 10, Vec2(50.0, 0.0), 60.0).x(), 35.0);
}

TEST(StrategicPosition, BehindTheBallRoleStaysBehindTheBall) {
  const auto set = makeSet();
  // Defender: -30 + 0.5 * (-50) = -55 -> clamp -44; ball at -50 pulls it back to the ball's x.
  const Vec2 p = strategicPosition(set.play(), set, 2, Vec2(-48.0, 0.0), 52.5);
  EXPECT_DOUBLE_EQ(p.x(), -48.0);
  // A midfielder has no such limit: -10 + 0.5 * -20 = -20 is in front of a ball at -25.
  EXPECT_DOUBLE_EQ(strategicPosition(set.play(), set, 7, Vec2(-25.0, 0.0), 52.5).x(), -22.5);
}

TEST(StrategicPosition, ClippedToTheField) {
  const auto set = makeSet();
  // Forward y: 10 + 0.3 * 80 would be 34 -> field limit 33 (margin 1).
  const Vec2 p = strategicPosition(set.play(), set, 10, Vec2(0.0, 80.0), 52.5);
  EXPECT_DOUBLE_EQ(p.y(), 33.0);
  PositionLimits limits;
  limits.field_margin = 3.0;
  EXPECT_DOUBLE_EQ(strategicPosition(set.play(), set, 10, Vec2(0.0, -150.0), 52.5, limits).y(), -31.0);
}

TEST(StrategicPosition, KeptOnside) {
  const auto set = makeSet();
  // Forward would go to 5 + 0.6 * 7 = 9.2, but the offside line is at 8.
  const double line = offsideLineX(8.0, 7.0);
  EXPECT_DOUBLE_EQ(line, 8.0);
  EXPECT_DOUBLE_EQ(strategicPosition(set.play(), set, 10, Vec2(7.0, 0.0), line).x(), 7.5);
  // The ball further forward than the second-last opponent moves the line to the ball.
  EXPECT_DOUBLE_EQ(offsideLineX(15.0, 20.0), 20.0);
  // The line never lies in our own half.
  EXPECT_DOUBLE_EQ(offsideLineX(-20.0, -30.0), 0.0);
  EXPECT_DOUBLE_EQ(strategicPosition(set.play(), set, 10, Vec2(-30.0, 0.0), offsideLineX(-20.0, -30.0)).x(), -10.0);
}

TEST(StrategicPosition, AbsurdOffsideLineStillGivesAFieldPosition) {
  const auto set = makeSet();
  const Vec2 p = strategicPosition(set.play(), set, 10, Vec2(0.0, 0.0), -100.0);
  EXPECT_DOUBLE_EQ(p.x(), -51.5);
}

}  // namespace
}  // namespace pg
