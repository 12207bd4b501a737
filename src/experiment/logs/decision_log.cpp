#include "experiment/logs/decision_log.h"

#include <algorithm>
#include <array>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

#include "experiment/util/csv_text.h"
#include "experiment/util/files.h"

namespace pg::experiment {
namespace {

enum Column {
  kCycle, kAction, kReceiver, kPasserX, kPasserY, kTargetX, kTargetY, kProbability, kU1, kU2, kU3, kU4, kU5,
  kColumnCount
};
constexpr std::array<std::string_view, kColumnCount> kNames = {
    "cycle", "action", "receiver", "passer_x", "passer_y", "target_x", "target_y", "probability",
    "u1", "u2", "u3", "u4", "u5"};

using Positions = std::array<std::size_t, kColumnCount>;

Positions columnPositions(const std::vector<std::string_view>& header, const std::filesystem::path& file) {
  Positions at{};
  for (std::size_t c = 0; c < kNames.size(); ++c) {
    const auto found = std::find_if(header.begin(), header.end(),
                                    [&](std::string_view name) { return trimField(name) == kNames[c]; });
    if (found == header.end())
      throw std::runtime_error(file.string() + ": no column '" + std::string(kNames[c]) + "'");
    at[c] = static_cast<std::size_t>(found - header.begin());
  }
  return at;
}

std::optional<DecisionRow> parseRow(const std::vector<std::string_view>& fields, const Positions& at) {
  const auto field = [&](Column c) { return at[c] < fields.size() ? trimField(fields[at[c]]) : std::string_view(); };
  std::array<double, kColumnCount> v{};
  for (Column c : {kCycle, kReceiver, kPasserX, kPasserY, kTargetX, kTargetY, kProbability, kU1, kU2, kU3, kU4, kU5})
    if (!parseDouble(field(c), v[c])) return std::nullopt;
  const std::string_view action = field(kAction);
  if (action != "pass" && action != "dribble") return std::nullopt;
  DecisionRow row;
  row.cycle = static_cast<int>(v[kCycle]);
  row.dribble = action == "dribble";
  row.receiver = static_cast<int>(v[kReceiver]);
  row.passer = Vec2(v[kPasserX], v[kPasserY]);
  row.target = Vec2(v[kTargetX], v[kTargetY]);
  row.probability = v[kProbability];
  for (std::size_t j = 0; j < row.heuristics.size(); ++j) row.heuristics[j] = v[kU1 + j];
  return row;
}

}  // namespace

std::vector<DecisionRow> readDecisionLog(const std::filesystem::path& file) {
  if (!std::filesystem::is_regular_file(file)) throw std::runtime_error(file.string() + ": cannot open");
  const std::string text = readTextFile(file);
  std::vector<DecisionRow> rows;
  std::optional<Positions> positions;
  std::size_t start = 0;
  int line_number = 0;
  while (start < text.size()) {
    ++line_number;
    const std::size_t newline = text.find('\n', start);
    const bool complete = newline != std::string::npos;
    const std::string_view line(text.data() + start, (complete ? newline : text.size()) - start);
    start = complete ? newline + 1 : text.size();
    if (trimField(line).empty()) continue;
    const auto fields = splitCsv(line);
    if (!positions) {
      positions = columnPositions(fields, file);
      continue;
    }
    const auto row = parseRow(fields, *positions);
    if (row && complete) {
      rows.push_back(*row);
    } else if (start < text.size()) {
      throw std::runtime_error(file.string() + ": malformed line " + std::to_string(line_number));
    }
  }
  return rows;
}

}  // namespace pg::experiment
