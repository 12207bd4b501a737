#pragma once
// Table 1 of the paper (wins-draws-losses and goals per number of learning games N) from our
// evaluation results, with a win-rate interval and a test against the N = 0 (random vs random) rate.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "experiment/results/game_record.h"
#include "experiment/stats/win_statistics.h"

namespace pg::experiment {

struct PaperRow {
  int n = 0;
  int wins = 0, draws = 0, losses = 0;
  int goals_for = 0, goals_against = 0;
};

// The paper's Table 1 (30 games per row).
const std::vector<PaperRow>& paperTable1();

struct Table1Row {
  int n = 0;
  SeriesSummary ours;
  Interval win_rate_interval;      // 95 % Wilson interval of ours.wins / ours.games
  // P(X >= wins) under the N = 0 win rate; none for N = 0 itself and when that rate is 0 or 1.
  std::optional<double> p_value;
  std::optional<PaperRow> paper;
};

// One row per N in `results_by_n` (in increasing N).
std::vector<Table1Row> buildTable1(const std::map<int, std::vector<GameRecord>>& results_by_n);

std::string table1Markdown(const std::vector<Table1Row>& rows);
std::string table1Csv(const std::vector<Table1Row>& rows);

}  // namespace pg::experiment
