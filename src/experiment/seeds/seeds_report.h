#pragma once
// The combined table of several independent table1 runs (seed_runs.h): per N the W-D-L of each seed,
// the pooled win rate with its Wilson interval, and the spread of the win rate across seeds; Fig. 3
// with one curve per seed for each weight.
#include <filesystem>
#include <map>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "experiment/results/game_record.h"
#include "experiment/stats/win_statistics.h"

namespace pg::experiment {

struct SeedsRow {
  int n = 0;
  std::map<int, SeriesSummary> by_seed;  // the seeds with games at this N
  SeriesSummary pooled;
  Interval pooled_interval;  // 95 % Wilson interval of pooled wins / games
  // The win rate across seeds: min, max and the sample standard deviation (none below two seeds).
  double min_rate = 0.0, max_rate = 0.0;
  std::optional<double> sd_rate;
};

// results[seed][n]: the evaluation games of that seed's checkpoint n.
std::vector<SeedsRow> buildSeedsTable(const std::map<int, std::map<int, std::vector<GameRecord>>>& results);

std::string seedsMarkdown(const std::vector<SeedsRow>& rows, const std::vector<int>& seeds);
std::string seedsCsv(const std::vector<SeedsRow>& rows, const std::vector<int>& seeds);

// Reads OUT/seed_S/eval/N/eval.csv, writes OUT/seeds.md, OUT/seeds.csv and OUT/fig3_seeds.png (its
// data and script in OUT/figures_seeds/). Returns the files written; what could not be drawn is logged.
std::vector<std::filesystem::path> writeSeedsReport(const std::filesystem::path& out, const std::vector<int>& seeds,
                                                    const std::vector<int>& checkpoints, std::ostream& log,
                                                    int fig3_unum = 8);

}  // namespace pg::experiment
