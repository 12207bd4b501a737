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
  struct Crossing {
    Vec2 ball, vel;
  };
  // Balls crossing 8 to 12 m in front of a player at (-10, 0) facing +x: from the right, from the
  // left, and a diagonal one coming back towards it.
  const Crossing crossings[] = {{Vec2(0.0, -10.0), Vec2(0.0, 1.6)},
                                {Vec2(-2.0, 12.0), Vec2(0.0, -1.5)},
                                {Vec2(4.0, -6.0), Vec2(-1.2, 0.9)}};
  for (const Crossing& c : crossings) {
    SCOPED_TRACE("ball from " + vecText(c.ball) + " at " + vecText(c.vel));
    ScenarioSpec spec;
    spec.scenario = "intercept";
    spec.placement = {Vec2(-10.0, 0.0), 0.0, c.ball, c.vel};
    spec.cycles = 40;
    const ScenarioResult r = runScenario(spec);
    ASSERT_TRUE(r.completed) << r.diagnostics;
    const int cycles = firstKickableCycle(r);
    std::cout << "[live] intercept of a ball from " << vecText(c.ball) << ": kickable after " << cycles << " cycles"
              << std::endl;
    ASSERT_GE(cycles, 0) << "never kickable\n" << r.diagnostics;
    EXPECT_LE(cycles, 30);
  }
}

TEST(LiveBallSkills, TwentyMetrePassArrivesWithin2MetresOfItsTarget) {
  const Vec2 self(-20.0, 0.0);
  for (const double dir : {8.0, 40.0, -65.0}) {
    const Vec2 target = self + polar(20.0, AngleDeg(dir));
    SCOPED_TRACE("target " + vecText(target));
    ScenarioSpec spec;
    spec.scenario = "pass";
    spec.args = {"--a", std::to_string(target.x()), std::to_string(target.y())};
    spec.placement = {self, 0.0, self + Vec2(0.6, -0.1), Vec2::Zero()};
    spec.cycles = 50;
    const ScenarioResult r = runScenario(spec);
    ASSERT_TRUE(r.completed) << r.diagnostics;
    ASSERT_GT(kicksSent(r), 0) << "no kick\n" << r.diagnostics;
    // Closest approach of the ball's path (segments between cycles) to the target.
    double closest = 1e9;
    for (std::size_t i = 1; i < r.frames.size(); ++i)
      closest = std::min(closest, distanceToSegment(target, r.frames[i - 1].ball_pos, r.frames[i].ball_pos));
    std::cout << "[live] 20 m pass to " << vecText(target) << ": " << kicksSent(r) << " kick(s), closest approach "
              << closest << " m, ball at the end " << vecText(r.frames.back().ball_pos) << std::endl;
    EXPECT_LE(closest, 2.0);
  }
}

TEST(LiveBallSkills, MultiKickReachesAtLeast2p5MetresPerCycle) {
  const Vec2 self(-20.0, 0.0);
  // Ball in front of the player, then behind it (the planner must bring it round first).
  for (const Vec2& rel : {Vec2(0.5, 0.3), Vec2(-0.5, 0.3)}) {
    SCOPED_TRACE("ball at " + vecText(rel) + " from the player");
    ScenarioSpec spec;
    spec.scenario = "shoot";
    spec.args = {"--a", "52.5", "0"};
    spec.placement = {self, 0.0, self + rel, Vec2::Zero()};
    spec.cycles = 15;
    const ScenarioResult r = runScenario(spec);
    ASSERT_TRUE(r.completed) << r.diagnostics;
    // The ball's speed right after the last kick is its displacement in the next step.
    double fastest = 0.0;
    for (std::size_t i = 1; i < r.frames.size(); ++i)
      fastest = std::max(fastest, (r.frames[i].ball_pos - r.frames[i - 1].ball_pos).norm());
    std::cout << "[live] shot, ball at " << vecText(rel) << ": " << kicksSent(r) << " kick(s), top ball speed "
              << fastest << " m/cycle" << std::endl;
    ASSERT_GT(kicksSent(r), 0) << r.diagnostics;
    EXPECT_GE(fastest, 2.5);
  }
}

TEST(LiveBallSkills, GoalieCatchesShotsAtIt) {
  struct Shot {
    Vec2 from, at;
    double speed;
  };
  const Shot shots[] = {{Vec2(-38.0, 4.0), Vec2(-51.0, 0.5), 2.2},
                        {Vec2(-40.0, -10.0), Vec2(-52.0, -1.0), 2.4},
                        {Vec2(-35.0, 0.0), Vec2(-52.5, 2.0), 2.5}};
  for (const Shot& shot : shots) {
    SCOPED_TRACE("shot from " + vecText(shot.from));
    ScenarioSpec spec;
    spec.scenario = "goalie";
    spec.args = {"--goalie"};
    spec.placement = {Vec2(-50.0, 0.0), 0.0, shot.from, shot.speed * (shot.at - shot.from).normalized()};
    spec.cycles = 30;
    const ScenarioResult r = runScenario(spec);
    ASSERT_TRUE(r.completed) << r.diagnostics;
    const auto caught = std::find_if(r.referee.begin(), r.referee.end(),
                                     [](const auto& m) { return m.second == "goalie_catch_ball_l"; });
    const auto goal = std::find_if(r.referee.begin(), r.referee.end(),
                                   [](const auto& m) { return m.second.rfind("goal_", 0) == 0; });
    std::cout << "[live] goalie, shot from " << vecText(shot.from) << " at " << shot.speed << " m/cycle: "
              << (caught != r.referee.end() ? "caught at cycle " + std::to_string(caught->first - r.start_time)
                                            : std::string("not caught"))
              << (goal != r.referee.end() ? ", goal conceded" : "") << std::endl;
    EXPECT_NE(caught, r.referee.end()) << r.diagnostics;
    EXPECT_EQ(goal, r.referee.end());
  }
}

}  // namespace
}  // namespace pg::live
