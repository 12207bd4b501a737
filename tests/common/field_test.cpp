#include <gtest/gtest.h>

#include <set>

#include "common/field/landmarks.h"
#include "common/protocol/play_mode.h"

namespace pg {
namespace {

TEST(Landmarks, FiftyFiveUniqueNamesInEmissionOrder) {
  const auto& table = landmarks();
  std::set<std::string_view> names;
  for (const auto& l : table) names.insert(l.name);
  EXPECT_EQ(names.size(), 55u);
  EXPECT_EQ(table.front().name, "f c");
  EXPECT_EQ(table[8].name, "g r");
  EXPECT_EQ(table.back().name, "f l b 30");
}

TEST(Landmarks, CoordinatesFromTheSpec) {
  const auto pos = [](std::string_view n) { return landmarks()[static_cast<std::size_t>(*landmarkIndex(n))].position; };
  EXPECT_TRUE(pos("f c").isApprox(Vec2(0, 0)));
  EXPECT_TRUE(pos("f r t").isApprox(Vec2(52.5, -34)));
  EXPECT_TRUE(pos("f g l b").isApprox(Vec2(-52.5, 7.01)));
  EXPECT_TRUE(pos("f p r c").isApprox(Vec2(36, 0)));
  EXPECT_TRUE(pos("f t l 40").isApprox(Vec2(-40, -39)));
  EXPECT_TRUE(pos("f b r 10").isApprox(Vec2(10, 39)));
  EXPECT_TRUE(pos("f r b 30").isApprox(Vec2(57.5, 30)));
  EXPECT_TRUE(pos("f l 0").isApprox(Vec2(-57.5, 0)));
  EXPECT_FALSE(landmarkIndex("f x"));
  // Every flag lies on the pitch or in the 5 m margin band around it.
  for (const auto& l : landmarks()) {
    EXPECT_LE(std::abs(l.position.x()), 57.5);
    EXPECT_LE(std::abs(l.position.y()), 39.0);
  }
}

TEST(Landmarks, LinesAndPosts) {
  EXPECT_EQ(fieldLines()[*fieldLineIndex("l b")].from.y(), 34.0);
  EXPECT_EQ(fieldLines()[*fieldLineIndex("l l")].from.x(), -52.5);
  for (const Vec2& p : goalPostCenters()) {
    EXPECT_NEAR(std::abs(p.x()), 52.44, 1e-12);
    EXPECT_NEAR(std::abs(p.y()), 7.07, 1e-12);
  }
}

TEST(PlayMode, EveryStringRoundTrips) {
  for (int i = 1; i < kPlayModeCount; ++i) {
    const auto mode = static_cast<PlayMode>(i);
    EXPECT_EQ(parsePlayMode(toString(mode)), mode);
  }
  EXPECT_EQ(toString(PlayMode::IllegalDefenseRight), "illegal_defense_r");
  EXPECT_EQ(toString(PlayMode::FoulBallOutLeft), "foul_ballout_l");
  EXPECT_FALSE(parsePlayMode("goal_l_1"));
}

TEST(PlayMode, SidesAndAwards) {
  EXPECT_EQ(mirrored(PlayMode::KickInLeft), PlayMode::KickInRight);
  EXPECT_EQ(mirrored(PlayMode::CatchFaultRight), PlayMode::CatchFaultLeft);
  EXPECT_EQ(mirrored(PlayMode::PlayOn), PlayMode::PlayOn);
  EXPECT_EQ(withSide(PlayMode::GoalKickLeft, Side::Right), PlayMode::GoalKickRight);
  EXPECT_EQ(modeSide(PlayMode::OffsideRight), Side::Right);
  EXPECT_FALSE(modeSide(PlayMode::DropBall));
  EXPECT_TRUE(isSetPlayFor(PlayMode::CornerKickLeft, Side::Left));
  EXPECT_FALSE(isSetPlayFor(PlayMode::CornerKickLeft, Side::Right));
  EXPECT_TRUE(isOffenceBy(PlayMode::BackPassRight, Side::Right));
  EXPECT_TRUE(ballAwardedTo(PlayMode::OffsideRight, Side::Left));
  EXPECT_TRUE(ballAwardedTo(PlayMode::KickOffRight, Side::Right));
  EXPECT_FALSE(ballAwardedTo(PlayMode::GoalLeft, Side::Left));
  EXPECT_FALSE(ballAwardedTo(PlayMode::PlayOn, Side::Left));
}

}  // namespace
}  // namespace pg
