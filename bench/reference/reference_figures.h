#pragma once
// The figures of one game for the reference comparison (issue 21), from its game log: goals and who
// scored them, kicks, catches, tackles, fouls and cards, back passes, play-mode changes by mode, the
// goalkeepers' and the ball's x positions (quantiles over the cycles of play), and the paper's
// possession episodes with the distribution of their length L (truth_possession.h).
#include <array>
#include <string>
#include <utility>
#include <vector>

#include "server/log/rcg_reader.h"
#include "truth_possession.h"

namespace pg::reference {

// (name, value) in a fixed order. Names: see figureDoc(). Counts are per game.
using Figures = std::vector<std::pair<std::string, double>>;

struct GameSummary {
  std::string left, right;  // team names
  int left_goals = 0, right_goals = 0;
  int last_time = 0;
};

GameSummary summaryOf(const pg::server::RcgLog& log);

// The snapshot of each show record, with the play mode in force (bench/common/rcg_touches.h).
std::vector<TruthSnapshot> snapshotsOf(const pg::server::RcgLog& log);

// The possession episodes of the game (both sides), computed by TruthPossession over snapshotsOf.
std::vector<SideEpisode> episodesOf(const pg::server::RcgLog& log);

Figures figuresOf(const pg::server::RcgLog& log);

// The time from which no player of the side (0 left, 1 right) sent the server another command up to
// the end of the log, when that silence lasted more than `min_cycles`; -1 otherwise. A team whose
// programs stopped (crashed, hung or were killed) makes no game of that team.
std::array<int, 2> silentFrom(const pg::server::RcgLog& log, int min_cycles = 100);

// True for figures that count events: a game without such a record counts 0 (a missing quantile
// is no value instead).
bool isCount(const std::string& name);

// The quantile q (0..1) of `values` by linear interpolation between order statistics; NaN if empty.
double quantile(std::vector<double> values, double q);

}  // namespace pg::reference
