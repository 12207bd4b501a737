// Game records: CSV rows, W-D-L and goal sums, durable append and resume after a torn row, merging.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "experiment/report/table1.h"
#include "experiment/results/game_record.h"
#include "experiment/results/merge.h"
#include "experiment/results/results_file.h"
#include "experiment/util/files.h"
#include "temp_dir.h"

namespace pg::experiment {
namespace {

GameRecord record(int game, Side subject, int left, int right) {
  GameRecord r;
  r.game = game;
  r.subject_side = subject;
  r.left_team = subject == Side::Left ? "PGEval" : "PGRandom";
  r.right_team = subject == Side::Left ? "PGRandom" : "PGEval";
  r.left_score = left;
  r.right_score = right;
  r.cycles = 6000;
  r.wall_seconds = 61.25;
  r.seed = 100000 + game;
  return r;
}

TEST(GameRecord, CsvRowRoundTrip) {
  const GameRecord r = record(7, Side::Right, 1, 3);
  const std::string row = toCsvRow(r);
  EXPECT_EQ(row, "7,right,PGRandom,PGEval,1,3,6000,61.2,100007");
  const auto back = parseCsvRow(row);
  ASSERT_TRUE(back);
  EXPECT_EQ(back->game, 7);
  EXPECT_EQ(back->subject_side, Side::Right);
  EXPECT_EQ(back->goalsFor(), 3);
  EXPECT_EQ(back->goalsAgainst(), 1);
  EXPECT_EQ(back->seed, 100007u);
}

TEST(GameRecord, RejectsMalformedRows) {
  EXPECT_FALSE(parseCsvRow("7,right,A,B,1,3,6000,61.2"));        // a field short
  EXPECT_FALSE(parseCsvRow("7,middle,A,B,1,3,6000,61.2,5"));     // no such side
  EXPECT_FALSE(parseCsvRow("7,left,A,B,1,x,6000,61.2,5"));       // not a number
  EXPECT_FALSE(parseCsvRow("0,left,A,B,1,3,6000,61.2,5"));       // games count from 1
  EXPECT_FALSE(parseCsvRow("7,left,A,B,-1,3,6000,61.2,5"));      // negative score
  EXPECT_FALSE(parseCsvRow("7,left,A,B,1,3,6000,61.2,5,extra")); // a field too many
}

TEST(Summary, CountsFromTheSubjectsSide) {
  // Subject left in odd games, right in even ones, as the series play them.
  const std::vector<GameRecord> games = {record(1, Side::Left, 2, 0), record(2, Side::Right, 2, 0),
                                         record(3, Side::Left, 1, 1), record(4, Side::Right, 0, 3),
                                         record(5, Side::Left, 0, 0)};
  const SeriesSummary s = summarize(games);
  EXPECT_EQ(s.games, 5);
  EXPECT_EQ(s.wins, 2);    // games 1 and 4
  EXPECT_EQ(s.draws, 2);   // games 3 and 5
  EXPECT_EQ(s.losses, 1);  // game 2
  EXPECT_EQ(s.goals_for, 2 + 0 + 1 + 3 + 0);
  EXPECT_EQ(s.goals_against, 0 + 2 + 1 + 0 + 0);
  EXPECT_EQ(formatWdl(s), "2-2-1");
  EXPECT_EQ(formatGoals(s), "6-3");
}

TEST(ResultsFile, AppendsAndReadsBack) {
  const TempDir dir;
  const auto file = dir.path() / "sub" / "eval.csv";
  const std::string header = csvHeader("evaluated_side");
  {
    ResultsWriter writer(file, header);
    EXPECT_TRUE(writer.existing().records.empty());
    writer.append(record(1, Side::Left, 1, 0));
    writer.append(record(2, Side::Right, 0, 0));
  }
  EXPECT_EQ(readTextFile(file), header + "\n1,left,PGEval,PGRandom,1,0,6000,61.2,100001\n" +
                                    "2,right,PGRandom,PGEval,0,0,6000,61.2,100002\n");
  const LoadedResults loaded = loadResults(file, header);
  ASSERT_EQ(loaded.records.size(), 2u);
  EXPECT_TRUE(hasGame(loaded, 2));
  EXPECT_FALSE(hasGame(loaded, 3));
  EXPECT_FALSE(loaded.dropped_partial_row);
}

TEST(ResultsFile, TornLastRowIsDroppedAndReplaced) {
  const TempDir dir;
  const auto file = dir.path() / "learn.csv";
  const std::string header = csvHeader("learning_side");
  {
    ResultsWriter writer(file, header);
    writer.append(record(1, Side::Left, 1, 0));
    writer.append(record(2, Side::Right, 0, 2));
  }
  // A kill in the middle of writing game 3's row leaves part of it without a newline.
  { std::ofstream(file, std::ios::app) << "3,left,PGEval,PGRan"; }
  const LoadedResults torn = loadResults(file, header);
  EXPECT_EQ(torn.records.size(), 2u);
  EXPECT_TRUE(torn.dropped_partial_row);
  EXPECT_FALSE(hasGame(torn, 3));  // so game 3 is played again
  {
    ResultsWriter writer(file, header);
    EXPECT_TRUE(writer.existing().dropped_partial_row);
    writer.append(record(3, Side::Left, 4, 1));
  }
  const LoadedResults healed = loadResults(file, header);
  ASSERT_EQ(healed.records.size(), 3u);
  EXPECT_FALSE(healed.dropped_partial_row);
  EXPECT_EQ(healed.records[2].left_score, 4);
}

TEST(ResultsFile, TornHeaderStartsAfresh) {
  const TempDir dir;
  const auto file = dir.path() / "eval.csv";
  { std::ofstream(file) << "game,evalu"; }
  const std::string header = csvHeader("evaluated_side");
  {
    ResultsWriter writer(file, header);
    writer.append(record(1, Side::Left, 0, 1));
  }
  EXPECT_EQ(loadResults(file, header).records.size(), 1u);
}

TEST(ResultsFile, RefusesCorruptionThatIsNotATornTail) {
  const TempDir dir;
  const auto file = dir.path() / "eval.csv";
  const std::string header = csvHeader("evaluated_side");
  { std::ofstream(file) << header << "\n1,left,A,B,1,0,10,1.0,5\ngarbage\n2,left,A,B,1,0,10,1.0,6\n"; }
  EXPECT_THROW(loadResults(file, header), std::runtime_error);
  { std::ofstream(file) << "other,header\n"; }
  EXPECT_THROW(loadResults(file, header), std::runtime_error);
  { std::ofstream(file) << header << "\n1,left,A,B,1,0,10,1.0,5\n1,left,A,B,1,0,10,1.0,5\n"; }
  EXPECT_THROW(loadResults(file, header), std::runtime_error);
}

TEST(Merge, SortsByGameAndRejectsConflicts) {
  const TempDir dir;
  const std::string header = csvHeader("evaluated_side");
  writeResults(dir.path() / "a.csv", header, {record(3, Side::Left, 1, 0)});
  writeResults(dir.path() / "b.csv", header, {record(1, Side::Left, 2, 2), record(2, Side::Right, 0, 1)});
  writeResults(dir.path() / "c.csv", header, {record(3, Side::Left, 1, 0)});  // the same game again
  const auto merged = mergeResults({dir.path() / "a.csv", dir.path() / "b.csv", dir.path() / "c.csv"}, header);
  ASSERT_EQ(merged.size(), 3u);
  EXPECT_EQ(merged[0].game, 1);
  EXPECT_EQ(merged[2].game, 3);
  writeResults(dir.path() / "d.csv", header, {record(3, Side::Left, 5, 0)});
  EXPECT_THROW(mergeResults({dir.path() / "a.csv", dir.path() / "d.csv"}, header), std::runtime_error);
  EXPECT_THROW(mergeResults({dir.path() / "missing.csv"}, header), std::runtime_error);
}

TEST(Table1, RowsAgainstTheRandomReference) {
  std::map<int, std::vector<GameRecord>> by_n;
  // N = 0: 1 win in 2 games; N = 5: 2 wins in 2 games.
  by_n[0] = {record(1, Side::Left, 1, 0), record(2, Side::Right, 1, 0)};
  by_n[5] = {record(1, Side::Left, 3, 0), record(2, Side::Right, 0, 2)};
  const auto rows = buildTable1(by_n);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_FALSE(rows[0].p_value);
  ASSERT_TRUE(rows[1].p_value);
  EXPECT_NEAR(*rows[1].p_value, 0.25, 1e-12);  // P(2 wins of 2 at rate 1/2)
  ASSERT_TRUE(rows[1].paper);
  EXPECT_EQ(rows[1].paper->wins, 22);
  const std::string md = table1Markdown(rows);
  EXPECT_NE(md.find("| 5 | 2 | 2-0-0 | 5-0 |"), std::string::npos) << md;
  EXPECT_NE(md.find("22-2-6 | 59-23"), std::string::npos) << md;
  const std::string csv = table1Csv(rows);
  EXPECT_NE(csv.find("\n5,2,2,0,0,5,0,1.0000,"), std::string::npos) << csv;
}

TEST(Table1, NoTestAgainstADegenerateReference) {
  std::map<int, std::vector<GameRecord>> by_n;
  by_n[0] = {record(1, Side::Left, 0, 0), record(2, Side::Right, 0, 0)};  // no win at N = 0
  by_n[1] = {record(1, Side::Left, 1, 0)};
  const auto rows = buildTable1(by_n);
  EXPECT_FALSE(rows[1].p_value);
  EXPECT_NE(table1Markdown(rows).find("| 1 | 1 | 1-0-0 | 1-0 | 1.00 [0.21, 1.00] | - |"), std::string::npos)
      << table1Markdown(rows);
}

}  // namespace
}  // namespace pg::experiment
