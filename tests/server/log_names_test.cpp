#include <gtest/gtest.h>

#include "server/app/auto_mode.h"
#include "server/log/log_names.h"

namespace pg::server {
namespace {

GameState game(const std::string& l, const std::string& r, int ls, int rs) {
  GameState g;
  g.team_names = {l, r};
  g.score = {ls, rs};
  return g;
}

TEST(LogNames, FollowRcssserversRules) {
  EXPECT_EQ(teamNameScore(game("HB_left", "HB_right", 0, 1)), "HB_left_0-vs-HB_right_1");
  EXPECT_EQ(teamNameScore(game("Alpha", "", 2, 0)), "Alpha_2-vs-null");
  LogNaming n;
  n.dir = "/tmp/logs";
  n.suffix = ".rcg";
  n.date_format = "%Y%m%d%H%M%S-";
  n.dated = false;
  EXPECT_EQ(n.runningPath(), "/tmp/logs/incomplete.rcg");
  EXPECT_EQ(n.finalPath(game("A", "B", 1, 2), 0), "/tmp/logs/A_1-vs-B_2.rcg");
  n.dated = true;
  const std::string dated = n.finalPath(game("A", "B", 1, 2), 0);
  EXPECT_EQ(dated.size(), std::string("/tmp/logs/").size() + 15 + std::string("A_1-vs-B_2.rcg").size());
  EXPECT_EQ(dated.substr(dated.size() - 14), "A_1-vs-B_2.rcg");
  n.fixed = true;
  n.fixed_name = "rcssserver";
  EXPECT_EQ(n.runningPath(), "/tmp/logs/rcssserver.rcg");
  EXPECT_EQ(n.finalPath(game("A", "B", 1, 2), 0), "/tmp/logs/rcssserver.rcg");
  EXPECT_EQ(withSlash("./"), "./");
  EXPECT_EQ(withSlash("logs"), "logs/");
}

// rcssserver's Logger: after a drawn game in which both teams took penalties each team's part gets
// "_PENALTYGOALS", plus 'w' for the winner of pen_random_winner's coin toss.
TEST(LogNames, PenaltyShootOutsAddThePenaltyGoals) {
  GameState g = game("A", "B", 1, 1);
  g.penalty_score = {4, 3};
  g.penalty_miss = {1, 2};
  EXPECT_EQ(teamNameScore(g), "A_1_4-vs-B_1_3");
  g.penalty_score = {3, 3};
  g.penalty_miss = {8, 8};
  g.penalty_winner = Side::Right;
  EXPECT_EQ(teamNameScore(g), "A_1_3-vs-B_1_3w");
  g.penalty_miss = {0, 8};
  g.penalty_score = {0, 0};
  EXPECT_EQ(teamNameScore(g), "A_1-vs-B_1") << "only when both teams took penalties";
}

TEST(AutoMode, KicksOffAfterTheWaitsAndEndsAfterGameOverWait) {
  ServerParam sp;
  sp.auto_mode = true;
  sp.kick_off_wait = 3;
  sp.connect_wait = 5;
  sp.game_over_wait = 2;
  {
    AutoMode a(sp);  // players missing: connect_wait
    for (int i = 0; i < 4; ++i) EXPECT_EQ(a.afterStep(PlayMode::BeforeKickOff, 0, false), AutoMode::Action::None);
    EXPECT_EQ(a.afterStep(PlayMode::BeforeKickOff, 0, false), AutoMode::Action::KickOff);
  }
  {
    AutoMode a(sp);  // all connected: kick_off_wait
    for (int i = 0; i < 2; ++i) EXPECT_EQ(a.afterStep(PlayMode::BeforeKickOff, 0, true), AutoMode::Action::None);
    EXPECT_EQ(a.afterStep(PlayMode::BeforeKickOff, 0, true), AutoMode::Action::KickOff);
    EXPECT_EQ(a.afterStep(PlayMode::PlayOn, 1, true), AutoMode::Action::None);
    // Half time (time > 0): kick_off_wait even with players missing.
    for (int i = 0; i < 2; ++i) EXPECT_EQ(a.afterStep(PlayMode::BeforeKickOff, 3000, false), AutoMode::Action::None);
    EXPECT_EQ(a.afterStep(PlayMode::BeforeKickOff, 3000, false), AutoMode::Action::KickOff);
    EXPECT_EQ(a.afterStep(PlayMode::TimeOver, 6000, true), AutoMode::Action::None);
    EXPECT_EQ(a.afterStep(PlayMode::TimeOver, 6000, true), AutoMode::Action::EndGame);
  }
  sp.auto_mode = false;
  AutoMode off(sp);
  for (int i = 0; i < 10; ++i) EXPECT_EQ(off.afterStep(PlayMode::BeforeKickOff, 0, true), AutoMode::Action::None);
}

}  // namespace
}  // namespace pg::server
