// Decision logs of evaluation games and the "what the midfielders chose" table of the report.
#include <gtest/gtest.h>

#include <fstream>

#include "experiment/logs/decision_log.h"
#include "experiment/report/policy_behaviour.h"
#include "temp_dir.h"

namespace pg::experiment {
namespace {
namespace fs = std::filesystem;

const char* kHeader = "cycle,options,action,receiver,passer_x,passer_y,target_x,target_y,probability,u1,u2,u3,u4,u5\n";

void writeLog(const fs::path& file, const std::string& rows) {
  fs::create_directories(file.parent_path());
  std::ofstream(file) << kHeader << rows;
}

TEST(DecisionLog, ReadsRowsByColumnNameAndSkipsATornLastLine) {
  const TempDir dir;
  const fs::path file = dir.path() / "mf_8.csv";
  writeLog(file, "120,10,pass,11,-10,5,20,-35,0.97,10,8,9,2,10\n130,10,dribble,8,3,4,3,4,0.5,10,6,9,2,9\n131,10,pa");
  const auto rows = readDecisionLog(file);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].cycle, 120);
  EXPECT_FALSE(rows[0].dribble);
  EXPECT_EQ(rows[0].receiver, 11);
  EXPECT_EQ(rows[0].passer, Vec2(-10, 5));
  EXPECT_EQ(rows[0].target, Vec2(20, -35));
  EXPECT_DOUBLE_EQ(rows[0].probability, 0.97);
  EXPECT_EQ(rows[0].heuristics, (std::array<double, 5>{10, 8, 9, 2, 10}));
  EXPECT_TRUE(rows[1].dribble);
  // A column order other than ours is read by name.
  std::ofstream(file) << "action,u5,u4,u3,u2,u1,cycle,receiver,passer_x,passer_y,target_x,target_y,probability\n"
                      << "dribble,9,2,8,7,10,7,8,1,2,1,2,0.25\n";
  const auto reordered = readDecisionLog(file);
  ASSERT_EQ(reordered.size(), 1u);
  EXPECT_EQ(reordered[0].cycle, 7);
  EXPECT_TRUE(reordered[0].dribble);
  EXPECT_EQ(reordered[0].heuristics, (std::array<double, 5>{10, 7, 8, 2, 9}));
}

TEST(DecisionLog, MalformedLinesAndMissingColumnsAreErrors) {
  const TempDir dir;
  const fs::path file = dir.path() / "mf_6.csv";
  writeLog(file, "120,10,kick,11,-10,5,20,-35,0.97,10,8,9,2,10\n130,10,dribble,8,3,4,3,4,0.5,10,6,9,2,9\n");
  EXPECT_THROW(readDecisionLog(file), std::runtime_error);
  std::ofstream(file) << "cycle,action\n1,pass\n";
  EXPECT_THROW(readDecisionLog(file), std::runtime_error);
  EXPECT_THROW(readDecisionLog(dir.path() / "missing.csv"), std::runtime_error);
}

TEST(PolicyBehaviour, CountsAndMeansOverEveryGameOfTheSeries) {
  const TempDir dir;
  // Game 1: a pass 30 m forward (to 10), a pass back to the goalkeeper (-40 in x, 30 in y: 50 m).
  writeLog(dir.path() / "games/eval_001/decisions/mf_7.csv",
           "10,11,pass,10,0,0,30,0,1,10,5,9,2,9\n20,11,pass,1,-10,0,-50,30,0.8,10,10,10,2,8\n");
  // Game 2: a dribble. A game without decision logs (folder missing) does not count.
  writeLog(dir.path() / "games/eval_002/decisions/mf_8.csv", "15,9,dribble,8,5,5,5,5,0.6,10,5,9,2,9\n");
  fs::create_directories(dir.path() / "games/eval_003");
  const PolicyBehaviour b = summarizeDecisions(dir.path());
  EXPECT_EQ(b.games, 2);
  EXPECT_EQ(b.decisions, 3);
  EXPECT_EQ(b.dribbles, 1);
  EXPECT_EQ(b.passes, 2);
  EXPECT_EQ(b.forward_passes, 1);
  EXPECT_EQ(b.goalkeeper_passes, 1);
  EXPECT_DOUBLE_EQ(b.advance_sum, 30.0 - 40.0);
  EXPECT_DOUBLE_EQ(b.length_sum, 30.0 + 50.0);
  EXPECT_DOUBLE_EQ(b.probability_sum, 2.4);

  const std::string md = policyBehaviourMarkdown({{0, PolicyBehaviour{}}, {5, b}});
  EXPECT_NE(md.find("| 0 | 0 | no decision logs |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 5 | 2 | 1.5 | 33 % | 50 % | 50 % | -5.0 | 40.0 | 0.80 |"), std::string::npos) << md;
}

TEST(PolicyBehaviour, LearningBehaviourPerGameInGameOrder) {
  const TempDir dir;
  writeLog(dir.path() / "games/learn_002/decisions/mf_6.csv",
           "10,11,pass,1,0,0,-40,0,0.1,10,10,10,2,8\n11,11,pass,4,0,0,-20,0,0.1,10,10,10,2,8\n");
  writeLog(dir.path() / "games/learn_001/decisions/mf_6.csv",
           "10,11,pass,10,0,0,20,0,0.1,10,5,9,2,9\n12,11,dribble,6,0,0,0,0,0.1,10,5,9,2,9\n");
  writeLog(dir.path() / "games/eval_001/decisions/mf_6.csv", "10,11,dribble,6,0,0,0,0,1,10,5,9,2,9\n");
  const BehaviourFigure figure =
      drawLearningBehaviour(dir.path(), dir.path() / "figures", dir.path() / "learning_behaviour.png");
  ASSERT_FALSE(figure.written.empty());
  std::ifstream in(dir.path() / "figures" / "learning_behaviour.csv");
  std::string header, first, second, extra;
  std::getline(in, header);
  std::getline(in, first);
  std::getline(in, second);
  EXPECT_EQ(header, "game,decisions,dribble_share,forward_pass_share,goalkeeper_pass_share,mean_pass_gain_x");
  EXPECT_EQ(first, "1,2,0.5000,1.0000,0.0000,20.00");
  EXPECT_EQ(second, "2,2,0.0000,0.0000,0.5000,-30.00");
  EXPECT_FALSE(std::getline(in, extra));  // the evaluation game is not a learning game
  if (figure.written.size() == 2) {
    EXPECT_GT(fs::file_size(dir.path() / "learning_behaviour.png"), 1000u);
  }
  EXPECT_FALSE(drawLearningBehaviour(dir.path() / "none", dir.path() / "f2", dir.path() / "x.png").notes.empty());
}

}  // namespace
}  // namespace pg::experiment
