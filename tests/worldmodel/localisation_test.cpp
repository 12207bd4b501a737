#include "worldmodel/localisation.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "see_samples.h"
#include "worldmodel/sensor_parser.h"

namespace pg {
namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 1e9 : v[v.size() / 2];
}

TEST(Localisation, PoseFromTheRealServerSamples) {
  const auto samples = test::readSeeSamples();
  ASSERT_EQ(samples.size(), 35u);
  SensorParser parser;
  std::vector<double> pos_errors, head_errors;
  for (const auto& s : samples) {
    const auto see = std::get<VisualObservation>(parser.parse(s.see));
    const auto pose = estimatePose(see, SideFrame(Side::Left));
    ASSERT_TRUE(pose.has_value()) << s.see;
    const double pos_error = (pose->pos - Vec2(s.x, s.y)).norm();
    const double head_error = angleBetween(pose->head, AngleDeg(s.head));
    pos_errors.push_back(pos_error);
    head_errors.push_back(head_error);
    EXPECT_LT(pos_error, 1.0) << s.see;
    EXPECT_LT(head_error, 2.0) << s.see;
    // Body = head - neck (neck from sense_body).
    EXPECT_LT(angleBetween(pose->head - AngleDeg(s.neck), AngleDeg(s.body)), 2.0);
  }
  const double med_pos = median(pos_errors), med_head = median(head_errors);
  EXPECT_LT(med_pos, 0.5);
  EXPECT_LT(med_head, 0.7);
  RecordProperty("median_position_error_m", std::to_string(med_pos));
  RecordProperty("median_head_error_deg", std::to_string(med_head));
  std::printf("localisation: median position error %.3f m, max %.3f m; median head error %.3f deg, max %.3f\n",
              med_pos, *std::max_element(pos_errors.begin(), pos_errors.end()), med_head,
              *std::max_element(head_errors.begin(), head_errors.end()));
}

TEST(Localisation, RightSideSeesTheMirroredPose) {
  // The same see interpreted by a right-side player: its own frame is the global one rotated by 180.
  SensorParser parser;
  for (const auto& s : test::readSeeSamples()) {
    const auto see = std::get<VisualObservation>(parser.parse(s.see));
    const auto pose = estimatePose(see, SideFrame(Side::Right));
    ASSERT_TRUE(pose.has_value());
    EXPECT_LT((pose->pos - Vec2(-s.x, -s.y)).norm(), 1.0);
    EXPECT_LT(angleBetween(pose->head, AngleDeg(s.head + 180.0)), 2.0);
  }
}

TEST(Localisation, BallPositionFromTheSamples) {
  SensorParser parser;
  std::vector<double> errors;
  for (const auto& s : test::readSeeSamples()) {
    const auto see = std::get<VisualObservation>(parser.parse(s.see));
    if (!see.ball) continue;
    const auto pose = estimatePose(see, SideFrame(Side::Left));
    ASSERT_TRUE(pose.has_value());
    const Vec2 ball = seenToPosition(pose->pos, pose->head, see.ball->dist, see.ball->dir);
    const double truth_dist = (Vec2(s.ball_x, s.ball_y) - Vec2(s.x, s.y)).norm();
    if (truth_dist < 20.0) errors.push_back((ball - Vec2(s.ball_x, s.ball_y)).norm());
  }
  ASSERT_GE(errors.size(), 5u);
  EXPECT_LT(median(errors), 1.0);
  std::printf("ball: %zu samples within 20 m, median error %.3f m\n", errors.size(), median(errors));
}

TEST(Localisation, FewFlagsAndHints) {
  VisualObservation see;
  EXPECT_FALSE(estimatePose(see, SideFrame(Side::Left)).has_value());
  // One flag straight ahead at 10 m with a head hint of 0: we stand 10 m in front of (f c).
  see.landmarks.push_back({0, 10.0, 0.0, std::nullopt, std::nullopt});
  EXPECT_FALSE(estimatePose(see, SideFrame(Side::Left)).has_value());
  const auto pose = estimatePose(see, SideFrame(Side::Left), AngleDeg(0.0));
  ASSERT_TRUE(pose.has_value());
  EXPECT_NEAR(pose->pos.x(), -10.0, 1e-9);
  EXPECT_NEAR(pose->pos.y(), 0.0, 1e-9);
}

TEST(Localisation, VelocityFromDistChgAndDirChg) {
  // An object 10 m straight ahead (head 0) moving away at 1 m/cycle and to +y at 0.5 m/cycle.
  const Vec2 v = seenToVelocity(Vec2(0.2, 0.0), AngleDeg(0.0), 10.0, 0.0, 0.8, 0.5 / 10.0 * kDegPerRad);
  EXPECT_NEAR(v.x(), 1.0, 1e-9);
  EXPECT_NEAR(v.y(), 0.5, 1e-9);
}

}  // namespace
}  // namespace pg
