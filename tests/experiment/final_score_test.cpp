// Reading the final score from a real rcssserver 19 game log and from our server's RESULT line.
#include <gtest/gtest.h>

#include <fstream>
#include <thread>

#include <zlib.h>

#include "experiment/logs/final_score.h"
#include "temp_dir.h"

namespace pg::experiment {
namespace {

const std::filesystem::path kAgent2dRcg =
    std::filesystem::path(PASSGRAD_TEST_DATA_DIR) / "rcssserver-19" / "agent2d-600-cycles.rcg";

TEST(FinalScore, RealAgent2dGameLog) {
  const auto score = readFinalScoreFromRcg(kAgent2dRcg);
  ASSERT_TRUE(score);
  EXPECT_EQ(score->left_team, "HB_left");
  EXPECT_EQ(score->right_team, "HB_right");
  EXPECT_EQ(score->left_score, 0);
  EXPECT_EQ(score->right_score, 1);
  EXPECT_EQ(score->cycle, 600);
}

TEST(FinalScore, LastTeamRecordWins) {
  const TempDir dir;
  const auto rcg = dir.path() / "game.rcg";
  std::ofstream(rcg) << "ULG6\n(team 1 A B 0 0)\n(show 1 ((b) 0 0 0 0))\n(team 300 A B 2 0)\n"
                        "(show 6000 ((b) 0 0 0 0))\n(team 6000 A B 2 1)\n";
  const auto score = readFinalScoreFromRcg(rcg);
  ASSERT_TRUE(score);
  EXPECT_EQ(score->left_score, 2);
  EXPECT_EQ(score->right_score, 1);
  EXPECT_EQ(score->cycle, 6000);
}

TEST(FinalScore, TeamRecordForms) {
  const auto plain = parseTeamRecord("(team 600 HB_left HB_right 0 1)");
  ASSERT_TRUE(plain);
  EXPECT_EQ(plain->right_score, 1);
  // With penalty shoot-out fields after the scores.
  const auto penalties = parseTeamRecord("(team 6000 A B 1 1 3 2 1 2)\r");
  ASSERT_TRUE(penalties);
  EXPECT_EQ(penalties->left_score, 1);
  EXPECT_FALSE(parseTeamRecord("(team 600 A B 0)"));
  EXPECT_FALSE(parseTeamRecord("(team 600 A B x 1)"));
  EXPECT_FALSE(parseTeamRecord("(show 600 A B 0 1)"));
}

TEST(FinalScore, NotAGameLog) {
  const TempDir dir;
  EXPECT_FALSE(readFinalScoreFromRcg(dir.path() / "missing.rcg"));
  std::ofstream(dir.path() / "binary.rcg") << "RCG\x04 binary";
  EXPECT_FALSE(readFinalScoreFromRcg(dir.path() / "binary.rcg"));
  std::ofstream(dir.path() / "noteam.rcg") << "ULG6\n(show 1 ((b) 0 0 0 0))\n";
  EXPECT_FALSE(readFinalScoreFromRcg(dir.path() / "noteam.rcg"));
}

TEST(FinalScore, ResultLine) {
  const auto score = findResultLine("starting\nRESULT Alpha 1 2 Beta\nbye\nRESULT Alpha 3 2 Beta\n");
  ASSERT_TRUE(score);
  EXPECT_EQ(score->left_team, "Alpha");
  EXPECT_EQ(score->left_score, 3);
  EXPECT_EQ(score->right_score, 2);
  EXPECT_EQ(score->right_team, "Beta");
  EXPECT_FALSE(findResultLine("RESULT Alpha one 2 Beta\n"));
  EXPECT_FALSE(findResultLine(""));
}

TEST(FinalScore, FinalLineOfOurServer) {
  const auto score = findFinalLine("soccer_server: players on ...\nFINAL 6000 (team 6000 Alpha Beta 2 1)\n"
                                   "RESULT Alpha 2 1 Beta\n");
  ASSERT_TRUE(score);
  EXPECT_EQ(score->left_team, "Alpha");
  EXPECT_EQ(score->right_team, "Beta");
  EXPECT_EQ(score->left_score, 2);
  EXPECT_EQ(score->right_score, 1);
  EXPECT_EQ(score->cycle, 6000);
  // The cycle is the later of the last show and the team record, as readFinalScoreFromRcg takes it.
  EXPECT_EQ(findFinalLine("FINAL 6001 (team 6000 A B 0 0)\n")->cycle, 6001);
  EXPECT_FALSE(findFinalLine("FINAL x (team 6000 A B 0 0)\n"));
  EXPECT_FALSE(findFinalLine("FINAL 6000 (team 6000 A B 0)\n"));
  EXPECT_FALSE(findFinalLine("RESULT Alpha 2 1 Beta\n"));
}

TEST(FinalScore, ReadsAGzippedGameLog) {
  const TempDir dir;
  const auto rcg = dir.path() / "A_2-vs-B_1.rcg.gz";
  gzFile file = gzopen(rcg.c_str(), "wb1");
  ASSERT_TRUE(file);
  std::string text = "ULG6\n(team 1 A B 0 0)\n";
  // Longer than one read block of the reader, and a line that spans two blocks.
  for (int t = 1; t <= 3000; ++t) text += "(show " + std::to_string(t) + " ((b) 0 0 0 0)" + std::string(100, ' ') + ")\n";
  text += "(team 3000 A B 2 1)";  // no newline at the end
  gzwrite(file, text.data(), static_cast<unsigned>(text.size()));
  gzclose(file);
  const auto score = readFinalScoreFromRcg(rcg);
  ASSERT_TRUE(score);
  EXPECT_EQ(score->left_score, 2);
  EXPECT_EQ(score->right_score, 1);
  EXPECT_EQ(score->cycle, 3000);
  const auto found = findGameLog(dir.path());
  ASSERT_TRUE(found);
  EXPECT_EQ(found->filename(), "A_2-vs-B_1.rcg.gz");
  std::ofstream(dir.path() / "incomplete.rcg.gz") << "";
  EXPECT_EQ(findGameLog(dir.path())->filename(), "A_2-vs-B_1.rcg.gz");
}

TEST(FinalScore, FindsTheFinishedGameLog) {
  const TempDir dir;
  EXPECT_FALSE(findGameLog(dir.path()));
  std::ofstream(dir.path() / "incomplete.rcg") << "ULG6\n";
  std::ofstream(dir.path() / "x.rcl") << "";
  EXPECT_FALSE(findGameLog(dir.path()));
  std::ofstream(dir.path() / "20261212053342-A_0-vs-B_1.rcg") << "ULG6\n";
  const auto found = findGameLog(dir.path());
  ASSERT_TRUE(found);
  EXPECT_EQ(found->filename(), "20261212053342-A_0-vs-B_1.rcg");
}

}  // namespace
}  // namespace pg::experiment
