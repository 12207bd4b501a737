// table1's games with the evaluations beside the learning (jobs > 1): the shared game slots, the
// per-series line logs, and a whole table1 on stand-in programs, which must give the same results as
// the same table1 played in order.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <regex>
#include <sstream>
#include <thread>
#include <vector>

#include "experiment/report/run_report.h"
#include "experiment/results/results_file.h"
#include "experiment/run/game_slots.h"
#include "experiment/series/line_log.h"
#include "experiment/series/table1_series.h"
#include "experiment/util/files.h"
#include "fake_settings.h"
#include "result_rows.h"
#include "temp_dir.h"

namespace pg::experiment {
namespace fs = std::filesystem;
namespace {

using testing::rowsWithoutWallTime;

TEST(GameSlots, NeverLendMoreThanTheirCount) {
  GameSlots slots(3);
  std::atomic<int> holding{0}, most{0}, games{0};
  std::vector<std::jthread> series;
  for (int t = 0; t < 8; ++t)
    series.emplace_back([&] {
      for (int g = 0; g < 5; ++g) {
        const auto lease = slots.acquire({});
        ASSERT_TRUE(lease);
        const int now = ++holding;
        for (int seen = most.load(); now > seen && !most.compare_exchange_weak(seen, now);) {
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
        --holding;
        ++games;
      }
    });
  series.clear();  // joins
  EXPECT_EQ(games.load(), 40);
  EXPECT_LE(most.load(), 3);
  EXPECT_GE(most.load(), 1);
  EXPECT_EQ(slots.freeSlots(), 3);  // every lease gave its slot back
}

TEST(GameSlots, AWaitEndsWhenTheSeriesIsStopped) {
  GameSlots slots(1);
  const auto held = slots.acquire({});
  ASSERT_TRUE(held);
  std::atomic<bool> stop{false};
  std::jthread stopper([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(150));
    stop = true;
  });
  EXPECT_FALSE(slots.acquire([&] { return stop.load(); }));
  EXPECT_THROW(holdSlot(&slots, [] { return true; }), GameInterrupted);
  EXPECT_FALSE(holdSlot(nullptr, [] { return true; }));  // no slots: a series alone waits for nothing
}

TEST(LineLog, LinesOfSeriesWritingAtOnceNeverMix) {
  std::ostringstream out;
  SharedLog shared(out);
  {
    std::vector<std::jthread> writers;
    for (const std::string label : {"[learn] ", "[eval N=0] "})
      writers.emplace_back([&shared, label] {
        LineLog log(shared, label);
        for (int i = 0; i < 500; ++i) log << "game " << i << " of 500: a - b" << "\n";
        log << "unfinished";  // a last line without its newline is still written whole
      });
  }
  std::istringstream lines(out.str());
  const std::regex line_form(R"((\[learn\] |\[eval N=0\] )(game (\d+) of 500: a - b|unfinished))");
  int count = 0, next_learn = 0, next_eval = 0;
  for (std::string line; std::getline(lines, line); ++count) {
    std::smatch m;
    ASSERT_TRUE(std::regex_match(line, m, line_form)) << line;
    if (m[2] == "unfinished") continue;
    int& next = m[1] == "[learn] " ? next_learn : next_eval;
    EXPECT_EQ(std::stoi(m[3]), next++) << line;  // each series' lines in its own order
  }
  EXPECT_EQ(count, 1002);
}

std::pair<LearningConfig, std::vector<PlannedEvaluation>> fakeTable1(const fs::path& run, const fs::path& root) {
  LearningConfig learning;
  learning.out = run;
  learning.games = 3;
  learning.seed = 4;
  learning.checkpoints = {1, 3};
  learning.game = fakeSettings(root);
  std::vector<PlannedEvaluation> evaluations;
  for (const int n : {0, 1, 3}) {
    EvaluationConfig e;
    e.out = evaluationFolder(run, n);
    if (n > 0) e.weights = LearningLayout(run).checkpoint(n);
    e.games = 2;
    e.seed = 4;
    e.game = fakeSettings(root);
    evaluations.push_back({n, e});
  }
  return {learning, evaluations};
}


TEST(Table1Series, EvaluationsBesideTheLearningGiveTheResultsOfATable1InOrder) {
  const TempDir dir;
  PortAllocator ports(defaultFirstPort(), 60000);
  const fs::path in_order = dir.path() / "in_order", beside = dir.path() / "beside";
  std::ostringstream log_in_order, log_beside;
  {
    auto [learning, evaluations] = fakeTable1(in_order, dir.path());
    runTable1Games(learning, evaluations, 1, ports, log_in_order);
  }
  {
    auto [learning, evaluations] = fakeTable1(beside, dir.path());
    runTable1Games(learning, evaluations, 2, ports, log_beside);
  }
  ASSERT_EQ(readTextFile(in_order / "learn.csv").find("wall_seconds"), readTextFile(beside / "learn.csv").find("wall_seconds"));
  EXPECT_EQ(rowsWithoutWallTime(in_order / "learn.csv"), rowsWithoutWallTime(beside / "learn.csv"));
  for (const int n : {0, 1, 3}) {
    const fs::path a = evaluationResults(evaluationFolder(in_order, n));
    const fs::path b = evaluationResults(evaluationFolder(beside, n));
    EXPECT_EQ(loadResults(b, evaluationCsvHeader()).records.size(), 2u) << n;
    EXPECT_EQ(rowsWithoutWallTime(a), rowsWithoutWallTime(b)) << n;
  }
  for (const int n : {1, 3})
    EXPECT_EQ(readTextFile(LearningLayout(in_order).checkpoint(n) / "midfielder_8.weights"),
              readTextFile(LearningLayout(beside).checkpoint(n) / "midfielder_8.weights"));
  // In order, the random-pass teams' games (N = 0) come after the learning; beside it, they start with
  // it: the first N = 0 game ends before the last learning game.
  const std::string in_order_text = log_in_order.str(), beside_text = log_beside.str();
  EXPECT_GT(in_order_text.find("evaluation of N = 0"), in_order_text.find("game 3 of 3"));
  const auto first_eval = beside_text.find("[eval N=0] game ");
  const auto last_learn = beside_text.find("[learn] game 3 of 3");
  ASSERT_NE(first_eval, std::string::npos) << beside_text;
  ASSERT_NE(last_learn, std::string::npos) << beside_text;
  EXPECT_LT(first_eval, last_learn) << beside_text;
  // Resumed with nothing left, neither series plays a game.
  std::ostringstream again;
  auto [learning, evaluations] = fakeTable1(beside, dir.path());
  runTable1Games(learning, evaluations, 2, ports, again);
  EXPECT_EQ(again.str().find("] game "), std::string::npos) << again.str();
}

}  // namespace
}  // namespace pg::experiment
