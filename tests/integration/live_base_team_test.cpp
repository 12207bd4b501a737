// The goalkeeper of profile uva2003 (UvA's deMeer5_goalie) against our server: it catches a
// teammate's pass, and the referee calls the back pass.
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>

#include "live_scenario.h"

namespace pg::live {
namespace {

bool heard(const ScenarioResult& r, const std::string& message) {
  return std::any_of(r.referee.begin(), r.referee.end(), [&](const auto& m) { return m.second == message; });
}

ScenarioResult passToTheGoalie(const std::string& profile) {
  ScenarioSpec spec;
  spec.real_player = true;  // build/bin/player as the goalie, Live 1
  spec.args = {"--goalie", "--profile", profile};
  // Teammate Live 2 stands at the edge of the penalty area with the ball at its feet, facing the goal,
  // and passes it to the goalie.
  spec.teammate = TeammateSpec{"pass", {"--a", "-49", "0"}, Vec2(-37.0, 0.0), 180.0};
  spec.placement = {Vec2(-49.0, 0.0), 0.0, Vec2(-37.5, 0.0), Vec2::Zero()};
  spec.cycles = 40;
  return runScenario(spec);
}

TEST(LiveBaseTeam, Uva2003GoalieCatchesATeammatesPassAndConcedesABackPass) {
  const ScenarioResult r = passToTheGoalie("uva2003");
  ASSERT_TRUE(r.completed) << r.diagnostics;
  std::string modes;
  for (const auto& [time, message] : r.referee) modes += " " + std::to_string(time - r.start_time) + ":" + message;
  std::cout << "[live] uva2003 goalie, pass from a teammate:" << modes << std::endl;
  EXPECT_TRUE(heard(r, "back_pass_l")) << modes << "\n" << r.diagnostics;
}

TEST(LiveBaseTeam, PassgradGoalieDoesNotCatchIt) {
  const ScenarioResult r = passToTheGoalie("passgrad");
  ASSERT_TRUE(r.completed) << r.diagnostics;
  std::string modes;
  for (const auto& [time, message] : r.referee) modes += " " + std::to_string(time - r.start_time) + ":" + message;
  std::cout << "[live] passgrad goalie, pass from a teammate:" << modes << std::endl;
  EXPECT_FALSE(heard(r, "back_pass_l")) << modes;
  EXPECT_FALSE(heard(r, "goalie_catch_ball_l")) << modes;
}

}  // namespace
}  // namespace pg::live
