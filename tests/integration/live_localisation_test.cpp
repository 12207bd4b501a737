// Live: how well the player knows where it is (issue 4, items 1 and 2), with the server's noise on.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <iostream>

#include "live_scenario.h"

namespace pg::live {
namespace {

constexpr int kWarmUp = 4;  // cycles after the trainer's teleport before the estimates count

struct Errors {
  std::vector<double> position, body, ball;
  int rows = 0;
};

// Errors of the estimates against the truth, in the player's own frame, from cycle start+kWarmUp on.
// `use` picks the cycles that count (e.g. only while running).
Errors errorsOf(const ScenarioResult& r, const std::function<bool(const TruthPlayer&)>& use = {}) {
  Errors e;
  const auto justMoved = [&](int cycle) {
    for (int t : r.ball_moved_at)
      if (cycle >= t && cycle < t + kWarmUp) return true;
    return false;
  };
  for (const EstimateRow& row : r.rows) {
    if (row.cycle < r.start_time + kWarmUp || row.mode != "play_on") continue;
    const TruthFrame* f = r.frameAt(row.cycle);
    const TruthPlayer* me = f ? r.self(*f) : nullptr;
    if (!me || (use && !use(*me))) continue;
    ++e.rows;
    e.position.push_back((row.self - toOwnFrame(me->pos, r.side)).norm());
    const double own_body = r.side == Side::Left ? me->body : me->body + 180.0;
    e.body.push_back(std::abs(normalizeDeg(row.body - own_body)));
    if (row.ball_conf > 0.0 && !justMoved(row.cycle)) e.ball.push_back((row.ball - toOwnFrame(f->ball_pos, r.side)).norm());
  }
  return e;
}

void report(const std::string& what, const Errors& e) {
  std::cout << "[live] " << what << ": rows " << e.rows << ", median position error " << median(e.position)
            << " m, median body error " << median(e.body) << " deg";
  if (!e.ball.empty()) std::cout << ", " << e.ball.size() << " ball estimates, median ball error " << median(e.ball) << " m";
  std::cout << std::endl;
}

TEST(LiveLocalisation, StandingAndTurningOnTheLeftUnder0p5Metres) {
  ScenarioSpec spec;
  spec.scenario = "stand";
  spec.placement = {Vec2(-20.0, 10.0), 0.0, Vec2(0.0, 0.0), Vec2::Zero()};
  spec.cycles = 60;
  const ScenarioResult r = runScenario(spec);
  ASSERT_TRUE(r.completed) << r.diagnostics;
  const Errors e = errorsOf(r);
  report("standing, left", e);
  ASSERT_GE(e.rows, 50) << r.diagnostics;
  EXPECT_LT(median(e.position), 0.5);
}

TEST(LiveLocalisation, StandingOnTheRightUnder0p5Metres) {
  ScenarioSpec spec;
  spec.scenario = "stand";
  spec.right_side = true;
  spec.placement = {Vec2(25.0, -8.0), 90.0, Vec2(0.0, 0.0), Vec2::Zero()};
  spec.cycles = 60;
  const ScenarioResult r = runScenario(spec);
  ASSERT_TRUE(r.completed) << r.diagnostics;
  const Errors e = errorsOf(r);
  report("standing, right", e);
  ASSERT_GE(e.rows, 50) << r.diagnostics;
  EXPECT_LT(median(e.position), 0.5);
  EXPECT_LT(median(e.body), 5.0);  // the mirrored frame: a wrong side shows up as 180 degrees here
}

TEST(LiveLocalisation, RunningBetweenTwoPointsUnder0p5Metres) {
  ScenarioSpec spec;
  spec.scenario = "run";
  spec.args = {"--a", "-30", "-10", "--b", "-5", "-10"};
  spec.placement = {Vec2(-30.0, -10.0), 0.0, Vec2(-15.0, 5.0), Vec2::Zero()};
  spec.cycles = 80;
  const ScenarioResult r = runScenario(spec);
  ASSERT_TRUE(r.completed) << r.diagnostics;
  // see_global shows the velocity after the step's decay (player_decay 0.4): 0.2 = moving 0.5 m/cycle.
  const Errors e = errorsOf(r, [](const TruthPlayer& p) { return p.vel.norm() > 0.2; });
  report("running (moving > 0.5 m/cycle)", e);
  ASSERT_GE(e.rows, 30) << "the player hardly ran\n" << r.diagnostics;
  EXPECT_LT(median(e.position), 0.5);
}

TEST(LiveBallEstimate, BallAt20MetresUnder1Metre) {
  ScenarioSpec spec;
  spec.scenario = "watch";
  // The distance quantisation gives a fixed bias at any one distance, so the ball goes to five spots
  // 18 to 22 m away in turn (10 cycles each, the first cycles after each move not counted).
  const Vec2 self(-20.0, 0.0);
  const auto spot = [&](double dist, double dir_deg) { return Vec2(self + dist * polar(1.0, AngleDeg(dir_deg))); };
  spec.placement = {self, 0.0, spot(18.0, -20.0), Vec2::Zero()};
  spec.later_balls = {spot(19.0, -10.0), spot(20.0, 0.0), spot(21.0, 10.0), spot(22.0, 20.0)};
  spec.ball_period = 10;
  spec.cycles = 50;
  const ScenarioResult r = runScenario(spec);
  ASSERT_TRUE(r.completed) << r.diagnostics;
  const Errors e = errorsOf(r);
  report("ball at 20 m", e);
  // 46 rows, 30 of them outside the warm-up after each move; now and then the trainer ends a cycle
  // earlier and a row is missing (45 rows, 29 estimates: 1 run in 10 on 2026-12-17), so at least 28.
  ASSERT_GE(e.ball.size(), 28u) << r.diagnostics;
  EXPECT_LT(median(e.ball), 1.0);
}

}  // namespace
}  // namespace pg::live
