#include "experiment/results/game_record.h"

#include <charconv>
#include <cstdio>
#include <string>

namespace pg::experiment {
namespace {

std::vector<std::string_view> splitFields(std::string_view row) {
  std::vector<std::string_view> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = row.find(',', start);
    if (comma == std::string_view::npos) {
      fields.push_back(row.substr(start));
      return fields;
    }
    fields.push_back(row.substr(start, comma - start));
    start = comma + 1;
  }
}

template <typename Number>
bool parseNumber(std::string_view text, Number& value) {
  if (text.empty()) return false;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  return error == std::errc() && end == text.data() + text.size();
}

}  // namespace

std::string_view sideName(Side side) { return side == Side::Left ? "left" : "right"; }

std::optional<Side> parseSideName(std::string_view text) {
  if (text == "left") return Side::Left;
  if (text == "right") return Side::Right;
  return std::nullopt;
}

std::string csvHeader(std::string_view side_column) {
  return "game," + std::string(side_column) + ",left,right,left_score,right_score,cycles,wall_seconds,seed";
}

std::string toCsvRow(const GameRecord& r) {
  char wall[32];
  std::snprintf(wall, sizeof wall, "%.1f", r.wall_seconds);
  return std::to_string(r.game) + ',' + std::string(sideName(r.subject_side)) + ',' + r.left_team + ',' +
         r.right_team + ',' + std::to_string(r.left_score) + ',' + std::to_string(r.right_score) + ',' +
         std::to_string(r.cycles) + ',' + wall + ',' + std::to_string(r.seed);
}

std::optional<GameRecord> parseCsvRow(std::string_view row) {
  if (!row.empty() && row.back() == '\r') row.remove_suffix(1);
  const auto fields = splitFields(row);
  if (fields.size() != 9) return std::nullopt;
  GameRecord r;
  const auto side = parseSideName(fields[1]);
  if (!side || fields[2].empty() || fields[3].empty()) return std::nullopt;
  r.subject_side = *side;
  r.left_team = std::string(fields[2]);
  r.right_team = std::string(fields[3]);
  // from_chars for double is in libstdc++ 11+, which C++20 builds here have.
  if (!parseNumber(fields[0], r.game) || !parseNumber(fields[4], r.left_score) ||
      !parseNumber(fields[5], r.right_score) || !parseNumber(fields[6], r.cycles) ||
      !parseNumber(fields[7], r.wall_seconds) || !parseNumber(fields[8], r.seed))
    return std::nullopt;
  if (r.game < 1 || r.left_score < 0 || r.right_score < 0 || r.cycles < 0) return std::nullopt;
  return r;
}

SeriesSummary summarize(const std::vector<GameRecord>& records) {
  SeriesSummary s;
  for (const GameRecord& r : records) {
    ++s.games;
    s.goals_for += r.goalsFor();
    s.goals_against += r.goalsAgainst();
    if (r.goalsFor() > r.goalsAgainst())
      ++s.wins;
    else if (r.goalsFor() < r.goalsAgainst())
      ++s.losses;
    else
      ++s.draws;
  }
  return s;
}

std::string formatWdl(const SeriesSummary& s) {
  return std::to_string(s.wins) + '-' + std::to_string(s.draws) + '-' + std::to_string(s.losses);
}

std::string formatGoals(const SeriesSummary& s) {
  return std::to_string(s.goals_for) + '-' + std::to_string(s.goals_against);
}

}  // namespace pg::experiment
