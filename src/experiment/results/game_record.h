#pragma once
// One finished game of a series, as stored in one row of learn.csv / eval.csv.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "common/geom/side.h"

namespace pg::experiment {

struct GameRecord {
  int game = 0;                    // 1-based index in the series
  Side subject_side = Side::Left;  // side of the team the series is about (learning / evaluated team)
  std::string left_team;
  std::string right_team;
  int left_score = 0;
  int right_score = 0;
  int cycles = 0;
  double wall_seconds = 0.0;
  std::uint64_t seed = 0;

  int goalsFor() const { return subject_side == Side::Left ? left_score : right_score; }
  int goalsAgainst() const { return subject_side == Side::Left ? right_score : left_score; }
};

std::string_view sideName(Side side);  // "left" / "right"
std::optional<Side> parseSideName(std::string_view text);

// The CSV header for a series whose subject column is called `side_column`.
std::string csvHeader(std::string_view side_column);
std::string toCsvRow(const GameRecord& record);  // no trailing newline
// nullopt when the row does not have exactly the nine well-formed fields.
std::optional<GameRecord> parseCsvRow(std::string_view row);

// Wins, draws, losses and goals of the subject team over a set of games.
struct SeriesSummary {
  int games = 0;
  int wins = 0;
  int draws = 0;
  int losses = 0;
  int goals_for = 0;
  int goals_against = 0;
};

SeriesSummary summarize(const std::vector<GameRecord>& records);
std::string formatWdl(const SeriesSummary& summary);    // "14-5-11"
std::string formatGoals(const SeriesSummary& summary);  // "31-24"

}  // namespace pg::experiment
