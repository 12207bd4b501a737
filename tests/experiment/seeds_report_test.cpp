// table1 --seeds: the seed bases, and the combined table of several runs from fixed result files.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "experiment/cli/command_line.h"
#include "experiment/report/run_report.h"
#include "experiment/results/merge.h"
#include "experiment/results/results_file.h"
#include "experiment/seeds/seed_runs.h"
#include "experiment/seeds/seeds_report.h"
#include "experiment/series/evaluation_series.h"
#include "experiment/util/files.h"
#include "temp_dir.h"
#include "parse_for_test.h"

namespace pg::experiment {
namespace fs = std::filesystem;
namespace {

// A game of the evaluated team with the given score (sides alternate as in a series).
GameRecord game(int number, int goals_for, int goals_against) {
  GameRecord r;
  r.game = number;
  r.subject_side = number % 2 ? Side::Left : Side::Right;
  r.left_team = number % 2 ? "PGEval" : "PGRandom";
  r.right_team = number % 2 ? "PGRandom" : "PGEval";
  r.left_score = number % 2 ? goals_for : goals_against;
  r.right_score = number % 2 ? goals_against : goals_for;
  r.cycles = 6000;
  r.seed = 100000 + number;
  return r;
}

TEST(SeedRuns, SeedOneIsTheDefaultBaseAndNoTwoSeedsShareAGameSeed) {
  EXPECT_EQ(seedBase(1), 1u);
  EXPECT_EQ(seedBase(2), 1000001u);
  EXPECT_EQ(seedBase(3), 2000001u);
  // The largest evaluation seed of seed 1 (base + 100000 + k, k < 100000) stays below seed 2's first.
  EXPECT_LT(evaluationSeed(seedBase(1), 99999), learningSeed(seedBase(2), 1));
  EXPECT_EQ(seedFolder("/runs/x", 3), fs::path("/runs/x/seed_3"));
}

TEST(SeedRuns, Table1TakesTheSeedListAndTheReward) {
  const auto c = parseCommandLine({"table1", "--out", "/tmp/r", "--seeds", "1,2,3", "--reward", "territory",
                                   "--reward-baseline", "running_mean"},
                                  kInstall);
  const auto* t = std::get_if<Table1Command>(&c);
  ASSERT_TRUE(t) << std::get<UsageError>(c).message;
  EXPECT_EQ(t->seeds, (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(t->reward, "territory");
  const auto plain = parseCommandLine({"table1", "--out", "/tmp/r"}, kInstall);
  EXPECT_TRUE(std::get<Table1Command>(plain).seeds.empty());
  EXPECT_TRUE(std::get<Table1Command>(plain).reward.empty());
  for (const auto& bad : {"1,1", "0,1", "1,,2", "a", ""}) {
    const auto e = parseCommandLine({"table1", "--out", "/tmp/r", "--seeds", bad}, kInstall);
    ASSERT_TRUE(std::get_if<UsageError>(&e)) << bad;
    EXPECT_NE(std::get<UsageError>(e).message.find("--seeds"), std::string::npos) << bad;
  }
  const auto report = parseCommandLine({"report", "--out", "/tmp/r", "--seeds", "2,5"}, kInstall);
  ASSERT_TRUE(std::get_if<ReportCommand>(&report));
  EXPECT_EQ(std::get<ReportCommand>(report).seeds, (std::vector<int>{2, 5}));
  const auto both = parseCommandLine({"table1", "--out", "/tmp/r", "--seeds", "1,2", "--seed", "4"}, kInstall);
  ASSERT_TRUE(std::get_if<UsageError>(&both));
  EXPECT_NE(std::get<UsageError>(both).message.find("replaces --seed"), std::string::npos);
}

TEST(SeedsTable, PoolsTheSeedsAndGivesTheirSpread) {
  std::map<int, std::map<int, std::vector<GameRecord>>> results;
  // N = 0: seed 1 wins 1 of 3, seed 2 wins 2 of 3; N = 50: seed 1 3 of 3, seed 2 none (1 draw), seed 3 missing.
  results[1][0] = {game(1, 2, 1), game(2, 0, 1), game(3, 1, 1)};
  results[2][0] = {game(1, 2, 1), game(2, 3, 1), game(3, 0, 4)};
  results[1][50] = {game(1, 2, 1), game(2, 3, 1), game(3, 1, 0)};
  results[2][50] = {game(1, 1, 1), game(2, 0, 1), game(3, 0, 2)};
  results[3][50] = {};
  const auto rows = buildSeedsTable(results);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].n, 0);
  EXPECT_EQ(rows[0].pooled.games, 6);
  EXPECT_EQ(rows[0].pooled.wins, 3);
  EXPECT_EQ(rows[0].pooled.draws, 1);
  EXPECT_EQ(rows[0].pooled.losses, 2);
  EXPECT_EQ(rows[0].pooled.goals_for, 8);
  EXPECT_EQ(rows[0].pooled.goals_against, 9);
  const Interval expected = wilsonInterval(3, 6);
  EXPECT_DOUBLE_EQ(rows[0].pooled_interval.low, expected.low);
  EXPECT_DOUBLE_EQ(rows[0].pooled_interval.high, expected.high);
  EXPECT_DOUBLE_EQ(rows[0].min_rate, 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(rows[0].max_rate, 2.0 / 3.0);
  ASSERT_TRUE(rows[0].sd_rate);
  EXPECT_NEAR(*rows[0].sd_rate, std::sqrt(2.0 * (1.0 / 6.0) * (1.0 / 6.0)), 1e-12);  // sample sd of 1/3, 2/3
  EXPECT_EQ(rows[1].by_seed.size(), 2u);  // seed 3 has no games at N = 50
  EXPECT_DOUBLE_EQ(rows[1].min_rate, 0.0);
  EXPECT_DOUBLE_EQ(rows[1].max_rate, 1.0);
  EXPECT_NEAR(*rows[1].sd_rate, std::sqrt(0.5), 1e-12);

  const std::string md = seedsMarkdown(rows, {1, 2, 3});
  EXPECT_NE(md.find("| 0 | 1-1-1 (3-3) | 2-0-1 (5-6) | - | 3-1-2 | 8-9 | 50 % ["), std::string::npos) << md;
  EXPECT_NE(md.find("| 50 | 3-0-0 (6-2) | 0-1-2 (1-4) | - | 3-1-2 | 7-6 | 50 % ["), std::string::npos) << md;
  EXPECT_NE(md.find("0 % - 100 %, sd 70.7 %"), std::string::npos) << md;
  const std::string csv = seedsCsv(rows, {1, 2, 3});
  std::istringstream lines(csv);
  std::string header, n0, n50;
  std::getline(lines, header);
  std::getline(lines, n0);
  std::getline(lines, n50);
  EXPECT_EQ(header.rfind("n,seed1_games,seed1_wins,", 0), 0u);
  EXPECT_EQ(n0.rfind("0,3,1,1,1,3,3,3,2,0,1,5,6,,,,,,,6,3,1,2,8,9,0.5000,", 0), 0u) << n0;
  EXPECT_NE(n50.find(",2,0.0000,1.0000,0.7071"), std::string::npos) << n50;
}

TEST(SeedsTable, IsWrittenFromTheSeedsRunFolders) {
  const TempDir dir;
  const fs::path out = dir.path() / "seeds";
  writeResults(evaluationResults(evaluationFolder(seedFolder(out, 1), 0)), evaluationCsvHeader(),
               {game(1, 1, 0), game(2, 0, 0)});
  writeResults(evaluationResults(evaluationFolder(seedFolder(out, 2), 0)), evaluationCsvHeader(), {game(1, 0, 3)});
  writeResults(evaluationResults(evaluationFolder(seedFolder(out, 2), 10)), evaluationCsvHeader(), {game(1, 2, 3)});
  std::ostringstream log;
  const auto written = writeSeedsReport(out, {1, 2}, {0, 10}, log);
  ASSERT_GE(written.size(), 2u);
  const std::string md = readTextFile(out / "seeds.md");
  EXPECT_NE(md.find("| 0 | 1-1-0 (1-0) | 0-0-1 (0-3) | 1-1-1 | 1-3 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 10 | - | 0-0-1 (2-3) | 0-0-1 | 2-3 |"), std::string::npos) << md;
  EXPECT_NE(log.str().find("no episode log"), std::string::npos) << log.str();  // no learning yet: no figure
}

}  // namespace
}  // namespace pg::experiment
