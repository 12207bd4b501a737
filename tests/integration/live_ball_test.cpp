// Live: the ball skills on the real server, noise on (issue 4, items 3 to 6). Truth from see_global.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>

#include "live_scenario.h"

namespace pg::live {
namespace {

double distanceToSegment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

// First cycle (relative to the start) in which the ball was within our kickable area; -1 if never.
int firstKickableCycle(const ScenarioResult& r) {
  const double area = r.type.kickableArea(r.sp);
  for (const TruthFrame& f : r.frames)
    if (const TruthPlayer* me = r.self(f); me && (f.ball_pos - me->pos).norm() <= area) return f.time - r.start_time;
  return -1;
}

int kicksSent(const ScenarioResult& r) {
  return static_cast<int>(std::count_if(r.rows.begin(), r.rows.end(),
                                        [](const EstimateRow& row) { return row.body_cmd.rfind("(kick", 0) == 0; }));
}

TEST(LiveBallSkills, InterceptsABallPassedAcrossWithin30Cycles) {
  ScenarioSpec spec;
  spec.scenario = "intercept";
  // The ball crosses 10 m in front of the player from right to left at 1.6 m/cycle.
  spec.placement = {Vec2(-10.0, 0.0), 0.0, Vec2(0.0, -10.0), Vec2(0.0, 1.6)};
  spec.cycles = 40;
  const ScenarioResult r = runScenario(spec);
  ASSERT_TRUE(r.completed) << r.diagnostics;
  const int cycles = firstKickableCycle(r);
  std::cout << "[live] intercept: ball kickable after " << cycles << " cycles" << std::endl;
  ASSERT_GE(cycles, 0) << "never kickable\n" << r.diagnostics;
  EXPECT_LE(cycles, 30);
}

TEST(LiveBallSkills, TwentyMetrePassArrivesWithin2MetresOfItsTarget) {
  const Vec2 target(0.0, 3.0);
  ScenarioSpec spec;
  spec.scenario = "pass";
  spec.args = {"--a", "0", "3"};
  spec.placement = {Vec2(-20.0, 0.0), 0.0, Vec2(-19.4, -0.1), Vec2::Zero()};
  spec.cycles = 50;
  const ScenarioResult r = runScenario(spec);
  ASSERT_TRUE(r.completed) << r.diagnostics;
  ASSERT_GT(kicksSent(r), 0) << "no kick\n" << r.diagnostics;
  // Closest approach of the ball's path (segments between cycles) to the target.
  double closest = 1e9;
  Vec2 stop_point = r.frames.empty() ? Vec2::Zero() : r.frames.back().ball_pos;
  for (std::size_t i = 1; i < r.frames.size(); ++i)
    closest = std::min(closest, distanceToSegment(target, r.frames[i - 1].ball_pos, r.frames[i].ball_pos));
  std::cout << "[live] 20 m pass to " << vecText(target) << ": " << kicksSent(r)
            << " kick(s), closest approach " << closest << " m, ball at the end " << vecText(stop_point)
            << std::endl;
  EXPECT_LE(closest, 2.0);
}

TEST(LiveBallSkills, MultiKickReachesAtLeast2p5MetresPerCycle) {
  ScenarioSpec spec;
  spec.scenario = "shoot";
  spec.args = {"--a", "52.5", "0"};
  spec.placement = {Vec2(-20.0, 0.0), 0.0, Vec2(-19.5, 0.3), Vec2::Zero()};
  spec.cycles = 15;
  const ScenarioResult r = runScenario(spec);
  ASSERT_TRUE(r.completed) << r.diagnostics;
  // The ball's speed right after the last kick is its displacement in the next step.
  double fastest = 0.0;
  for (std::size_t i = 1; i < r.frames.size(); ++i)
    fastest = std::max(fastest, (r.frames[i].ball_pos - r.frames[i - 1].ball_pos).norm());
  std::cout << "[live] shot: " << kicksSent(r) << " kick(s), top ball speed " << fastest << " m/cycle" << std::endl;
  ASSERT_GT(kicksSent(r), 0) << r.diagnostics;
  EXPECT_GE(fastest, 2.5);
}

TEST(LiveBallSkills, GoalieCatchesAShotAtIt) {
  ScenarioSpec spec;
  spec.scenario = "goalie";
  spec.args = {"--goalie"};
  const Vec2 from(-38.0, 4.0), at(-51.0, 0.5);
  spec.placement = {Vec2(-50.0, 0.0), 0.0, from, 2.2 * (at - from).normalized()};
  spec.cycles = 30;
  const ScenarioResult r = runScenario(spec);
  ASSERT_TRUE(r.completed) << r.diagnostics;
  const auto caught = std::find_if(r.referee.begin(), r.referee.end(),
                                   [](const auto& m) { return m.second == "goalie_catch_ball_l"; });
  const auto goal = std::find_if(r.referee.begin(), r.referee.end(),
                                 [](const auto& m) { return m.second.rfind("goal_", 0) == 0; });
  std::cout << "[live] goalie: " << (caught != r.referee.end() ? "caught at cycle " + std::to_string(caught->first)
                                                               : std::string("not caught"))
            << (goal != r.referee.end() ? ", goal conceded" : "") << std::endl;
  EXPECT_NE(caught, r.referee.end()) << r.diagnostics;
  EXPECT_EQ(goal, r.referee.end());
}

}  // namespace
}  // namespace pg::live
