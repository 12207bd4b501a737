// Episode CSV: rows round-trip, a reopened log appends and continues the numbering.
#include "learning/episode_log.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <vector>

#include "temp_dir.h"

namespace pg::learning {
namespace {

using testing::TempDir;

std::vector<std::string> lines(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::vector<std::string> out;
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

TEST(EpisodeLog, RowsRoundTrip) {
  const EpisodeLogRow row{17, 1200, 1260, 60, -1.0 / 60.0, 3, {0.1, -0.2, 1e-9, 12.5, 3.0 / 7.0}};
  const auto back = EpisodeLog::parseRow(EpisodeLog::formatRow(row));
  EXPECT_EQ(back.episode, 17);
  EXPECT_EQ(back.begin, 1200);
  EXPECT_EQ(back.end, 1260);
  EXPECT_EQ(back.length, 60);
  EXPECT_EQ(back.reward, row.reward);
  EXPECT_EQ(back.decisions, 3u);
  EXPECT_EQ(back.weights, row.weights);
  EXPECT_THROW(EpisodeLog::parseRow("1,2,3"), std::runtime_error);
  EXPECT_THROW(EpisodeLog::parseRow("1,2,3,4,x,6,1,2,3,4,5"), std::runtime_error);
}

TEST(EpisodeLog, WritesAHeaderOnceAndAppendsOnResume) {
  TempDir dir;
  const auto path = dir / "logs" / "mf8.csv";
  {
    EpisodeLog log(path);
    log.append(10, 40, -1.0 / 30.0, 2, Weights{1, 2, 3, 4, 5});
    log.append(50, 60, -0.1, 1, Weights{1, 2, 3, 4, 6});
    // Flushed per row: visible before the log is closed.
    EXPECT_EQ(lines(path).size(), 3u);
  }
  {
    EpisodeLog log(path);
    EXPECT_EQ(log.nextEpisode(), 3);
    log.append(70, 90, -0.05, 0, Weights{1, 2, 3, 4, 6});
  }
  const auto l = lines(path);
  ASSERT_EQ(l.size(), 4u);
  EXPECT_EQ(l[0], EpisodeLog::kHeader);
  const auto first = EpisodeLog::parseRow(l[1]);
  EXPECT_EQ(first.episode, 1);
  EXPECT_EQ(first.length, 30);
  EXPECT_EQ(first.reward, -1.0 / 30.0);
  EXPECT_EQ(EpisodeLog::parseRow(l[2]).weights[4], 6.0);
  const auto third = EpisodeLog::parseRow(l[3]);
  EXPECT_EQ(third.episode, 3);
  EXPECT_EQ(third.begin, 70);
  EXPECT_EQ(third.decisions, 0u);
}

TEST(EpisodeLog, ATornLastRowIsCutOffOnResume) {
  TempDir dir;
  const auto path = dir / "mf.csv";
  {
    EpisodeLog log(path);
    log.append(10, 40, -1.0 / 30.0, 2, Weights{});
  }
  { std::ofstream(path, std::ios::app) << "2,50,6"; }  // a row the killed run did not finish
  {
    EpisodeLog log(path);
    EXPECT_EQ(log.nextEpisode(), 2);
    log.append(50, 60, -0.1, 1, Weights{});
  }
  const auto l = lines(path);
  ASSERT_EQ(l.size(), 3u);
  EXPECT_EQ(EpisodeLog::parseRow(l[2]).end, 60);
}

TEST(EpisodeLog, AnotherFileIsNotAppendedTo) {
  TempDir dir;
  { std::ofstream(dir / "other.csv") << "cycle,x,y\n1,2,3\n"; }
  EXPECT_THROW(EpisodeLog(dir / "other.csv"), std::runtime_error);
}

}  // namespace
}  // namespace pg::learning
