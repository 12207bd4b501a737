// Matching the learning games' decisions with their episodes, and the run report's weights table.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "experiment/report/choice_rewards.h"
#include "experiment/report/run_report.h"
#include "experiment/util/files.h"
#include "temp_dir.h"

namespace pg::experiment {
namespace {
namespace fs = std::filesystem;

void write(const fs::path& file, const std::string& text) {
  fs::create_directories(file.parent_path());
  std::ofstream(file) << text;
}

const char* kDecisionHeader =
    "cycle,options,action,receiver,passer_x,passer_y,target_x,target_y,probability,u1,u2,u3,u4,u5\n";

// Two learning games of midfielder 7: the episode log runs on, its cycles start again in game 2.
void writeTwoGames(const fs::path& run) {
  write(run / "episodes" / "mf_7.csv",
        "episode,begin,end,L,r,decisions,w1,w2,w3,w4,w5\n"
        "1,10,50,40,-0.025,1,0,0,0,0,0\n2,60,70,10,-0.1,1,0,0,0,0,0\n"
        "3,5,105,100,-0.01,1,0,0,0,0,0\n4,200,204,4,-0.25,0,0,0,0,0,0\n");
  write(run / "games/learn_001/decisions/mf_7.csv",
        std::string(kDecisionHeader) +
            "20,11,pass,1,-10,0,-50,0,0.1,10,10,10,2,5\n"   // to the goalkeeper, episode 1
            "55,11,dribble,7,0,0,0,0,0.1,10,6,9,2,9\n"      // between episodes: not learned from
            "65,11,pass,10,0,0,20,0,0.1,4,4,8,6,10\n");     // forward, episode 2
  write(run / "games/learn_002/decisions/mf_7.csv",
        std::string(kDecisionHeader) +
            "50,11,pass,3,0,0,-15,5,0.1,8,9,9,2,7\n"        // back, episode 3 of game 2 (not game 1's)
            "202,11,pass,3,0,0,-15,5,0.1,8,9,9,2,7\n");     // an episode without decisions: none
}

double pearson(const std::vector<double>& x, const std::vector<double>& y) {
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < x.size(); ++i) mx += x[i] / static_cast<double>(x.size()), my += y[i] / static_cast<double>(y.size());
  double sxy = 0, sxx = 0, syy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxy += (x[i] - mx) * (y[i] - my);
    sxx += (x[i] - mx) * (x[i] - mx);
    syy += (y[i] - my) * (y[i] - my);
  }
  return sxy / std::sqrt(sxx * syy);
}

TEST(ChoiceRewards, EachDecisionGetsTheRewardOfItsOwnGamesEpisode) {
  const TempDir dir;
  writeTwoGames(dir.path());
  const ChoiceRewards c = analyseChoiceRewards(dir.path());
  EXPECT_EQ(c.matched, 3);
  EXPECT_EQ(c.unmatched, 2);
  EXPECT_EQ(c.dribbles.count, 0);
  ASSERT_EQ(c.goalkeeper_passes.count, 1);
  EXPECT_DOUBLE_EQ(c.goalkeeper_passes.reward_sum, -0.025);
  EXPECT_DOUBLE_EQ(c.goalkeeper_passes.length_sum, 40);
  ASSERT_EQ(c.forward_passes.count, 1);
  EXPECT_DOUBLE_EQ(c.forward_passes.reward_sum, -0.1);
  ASSERT_EQ(c.backward_passes.count, 1);
  EXPECT_DOUBLE_EQ(c.backward_passes.length_sum, 100);
  const std::vector<double> r = {-0.025, -0.1, -0.01};
  EXPECT_NEAR(c.correlation[0], pearson({10, 4, 8}, r), 1e-12);
  EXPECT_NEAR(c.correlation[3], pearson({2, 6, 2}, r), 1e-12);
  EXPECT_LT(c.correlation[3], 0.0);  // the attacking pass lost the ball soonest
  const std::string md = choiceRewardsMarkdown(c);
  EXPECT_NE(md.find("| pass to the goalkeeper | 1 | -0.0250 | 40.0 |"), std::string::npos) << md;
  EXPECT_NE(choiceRewardsMarkdown(analyseChoiceRewards(dir.path() / "none")).find("No decisions"), std::string::npos);
}

TEST(RunReport, ListsTheCheckpointWeightsAndTheChoiceTables) {
  const TempDir dir;
  writeTwoGames(dir.path());
  write(dir.path() / "checkpoints/5/midfielder_8.weights",
        "passgrad-weights 1\nunum 8\nweights 0.5 -0.25 0 1e-05 2\ngames_learned 5\nepisodes_learned 9\nend\n");
  std::ostringstream log;
  writeRunReport(dir.path(), {0, 5}, log);
  const std::string md = readTextFile(dir.path() / "table1.md");
  EXPECT_NE(md.find("| 5 | 8 | 0.5000 | -0.2500 | 0.0000 | 0.0000 | 2.0000 |"), std::string::npos) << md;
  EXPECT_NE(md.find("## What the evaluated midfielders chose"), std::string::npos);
  EXPECT_NE(md.find("| pass forward (not to the goalkeeper) | 1 | -0.1000 | 10.0 |"), std::string::npos);
}

}  // namespace
}  // namespace pg::experiment
