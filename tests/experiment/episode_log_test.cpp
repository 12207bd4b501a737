// Episode logs of the midfielders and the r50 curve of Fig. 2.
#include <gtest/gtest.h>

#include <fstream>

#include "experiment/logs/episode_log.h"
#include "temp_dir.h"

namespace pg::experiment {
namespace {

TEST(TrailingMean, FullWindowsByHand) {
  // Window 3 over 1..6: means of (1,2,3), (2,3,4), (3,4,5), (4,5,6).
  const auto points = trailingMean({1, 2, 3, 4, 5, 6}, 3);
  ASSERT_EQ(points.size(), 4u);
  EXPECT_EQ(points[0].episode_count, 3);
  EXPECT_DOUBLE_EQ(points[0].value, 2.0);
  EXPECT_DOUBLE_EQ(points[3].value, 5.0);
  EXPECT_EQ(points[3].episode_count, 6);
}

TEST(TrailingMean, R50OverRewards) {
  // r = -1/L with L = 10 for 50 episodes, then L = 5 for 50: r50 goes from -0.1 to -0.2 linearly.
  std::vector<double> rewards(50, -0.1);
  rewards.insert(rewards.end(), 50, -0.2);
  const auto r50 = trailingMean(rewards, 50);
  ASSERT_EQ(r50.size(), 51u);
  EXPECT_NEAR(r50.front().value, -0.1, 1e-12);
  EXPECT_NEAR(r50[25].value, -0.15, 1e-12);  // episode 75: 25 of each
  EXPECT_NEAR(r50.back().value, -0.2, 1e-12);
}

TEST(TrailingMean, ShortLogGivesRunningMean) {
  const auto points = trailingMean({-1.0, -0.5}, 50);
  ASSERT_EQ(points.size(), 2u);
  EXPECT_DOUBLE_EQ(points[0].value, -1.0);
  EXPECT_DOUBLE_EQ(points[1].value, -0.75);
  EXPECT_TRUE(trailingMean({}, 50).empty());
}

TEST(EpisodeLog, ReadsColumnsByNameAndSkipsATornTail) {
  const TempDir dir;
  const auto file = dir.path() / "mf_8.csv";
  std::ofstream(file) << "episode,begin,end,L,r,decisions,w1,w2,w3,w4,w5\n"
                         "1,10,30,20,-0.05,2,0.1,0.2,0.3,0.4,0.5\n"
                         "2,40,50,10,-0.1,1,0.2,0.3,0.4,0.5,0.6\n"
                         "3,60,6";
  const auto rows = readEpisodeLog(file);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].length, 20);
  EXPECT_DOUBLE_EQ(rows[1].reward, -0.1);
  EXPECT_DOUBLE_EQ(rows[1].weights[4], 0.6);
  EXPECT_EQ(rows[1].decisions, 1);
}

TEST(EpisodeLog, OtherColumnOrderAndBadLines) {
  const TempDir dir;
  const auto file = dir.path() / "mf_6.csv";
  std::ofstream(file) << "r,episode,begin,end,L,decisions,w5,w4,w3,w2,w1\n-0.25,1,0,4,4,3,5,4,3,2,1\n";
  const auto rows = readEpisodeLog(file);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_DOUBLE_EQ(rows[0].reward, -0.25);
  EXPECT_DOUBLE_EQ(rows[0].weights[0], 1.0);
  EXPECT_DOUBLE_EQ(rows[0].weights[4], 5.0);
  std::ofstream(file) << "episode,begin,end,L,r,decisions,w1,w2,w3,w4,w5\nbad\n1,0,4,4,-0.25,3,1,2,3,4,5\n";
  EXPECT_THROW(readEpisodeLog(file), std::runtime_error);
  std::ofstream(file) << "episode,begin,end,r\n";
  EXPECT_THROW(readEpisodeLog(file), std::runtime_error);
  EXPECT_THROW(readEpisodeLog(dir.path() / "missing.csv"), std::runtime_error);
}

TEST(EpisodeLog, FindsMidfielderLogs) {
  const TempDir dir;
  for (const char* name : {"mf_6.csv", "mf_10.csv", "mf_x.csv", "other.csv", "mf_7.txt"})
    std::ofstream(dir.path() / name) << "";
  const auto logs = findEpisodeLogs(dir.path());
  ASSERT_EQ(logs.size(), 2u);
  EXPECT_TRUE(logs.count(6));
  EXPECT_TRUE(logs.count(10));
}

}  // namespace
}  // namespace pg::experiment
