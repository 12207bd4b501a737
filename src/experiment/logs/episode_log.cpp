#include "experiment/logs/episode_log.h"

#include "experiment/util/csv_text.h"
#include "experiment/util/files.h"

#include <algorithm>
#include <charconv>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

namespace pg::experiment {
namespace {

constexpr std::array<std::string_view, 11> kColumns = {"episode", "begin", "end", "L",  "r",  "decisions",
                                                        "w1",      "w2",    "w3",  "w4", "w5"};

// Maps our column order to the file's; positional when the first line is data.
std::array<std::size_t, 11> columnPositions(const std::vector<std::string_view>& header, bool& is_header) {
  std::array<std::size_t, 11> positions{};
  double probe = 0.0;
  is_header = !header.empty() && !parseDouble(header[0], probe);
  for (std::size_t c = 0; c < kColumns.size(); ++c) {
    positions[c] = c;
    if (!is_header) continue;
    const auto found = std::find_if(header.begin(), header.end(),
                                    [&](std::string_view name) { return trimField(name) == kColumns[c]; });
    if (found == header.end()) throw std::runtime_error("episode log: no column '" + std::string(kColumns[c]) + "'");
    positions[c] = static_cast<std::size_t>(found - header.begin());
  }
  return positions;
}

std::optional<EpisodeRow> parseRow(const std::vector<std::string_view>& fields, const std::array<std::size_t, 11>& at) {
  std::array<double, 11> v{};
  for (std::size_t c = 0; c < at.size(); ++c)
    if (at[c] >= fields.size() || !parseDouble(fields[at[c]], v[c])) return std::nullopt;
  EpisodeRow row;
  row.episode = static_cast<long>(v[0]);
  row.begin = static_cast<long>(v[1]);
  row.end = static_cast<long>(v[2]);
  row.length = static_cast<long>(v[3]);
  row.reward = v[4];
  row.decisions = static_cast<int>(v[5]);
  std::copy(v.begin() + 6, v.end(), row.weights.begin());
  return row;
}

}  // namespace

std::vector<EpisodeRow> readEpisodeLog(const std::filesystem::path& file) {
  if (!std::filesystem::is_regular_file(file)) throw std::runtime_error(file.string() + ": cannot open");
  const std::string text = readTextFile(file);
  std::vector<EpisodeRow> rows;
  std::array<std::size_t, 11> positions{};
  bool have_positions = false;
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
    if (!have_positions) {
      bool is_header = false;
      positions = columnPositions(fields, is_header);
      have_positions = true;
      if (is_header) continue;
    }
    const auto row = parseRow(fields, positions);
    const bool is_last = start >= text.size();
    if (row && complete) {
      rows.push_back(*row);
    } else if (!is_last) {
      // A bad line with more data after it is corruption, not a torn append.
      throw std::runtime_error(file.string() + ": malformed line " + std::to_string(line_number));
    }
  }
  return rows;
}

std::map<int, std::filesystem::path> findEpisodeLogs(const std::filesystem::path& dir) {
  std::map<int, std::filesystem::path> logs;
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(dir, error)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("mf_", 0) != 0 || entry.path().extension() != ".csv") continue;
    const std::string_view digits = std::string_view(name).substr(3, name.size() - 3 - 4);
    int unum = 0;
    const auto [end, parse_error] = std::from_chars(digits.data(), digits.data() + digits.size(), unum);
    if (parse_error == std::errc() && end == digits.data() + digits.size()) logs[unum] = entry.path();
  }
  return logs;
}

std::vector<SeriesPoint> trailingMean(const std::vector<double>& values, std::size_t window) {
  std::vector<SeriesPoint> points;
  if (window == 0 || values.empty()) return points;
  const std::size_t first = values.size() < window ? 1 : window;
  double sum = 0.0;
  for (std::size_t i = 0; i < values.size(); ++i) {
    sum += values[i];
    if (i >= window) sum -= values[i - window];
    const std::size_t count = i + 1;
    if (count < first) continue;
    points.push_back({static_cast<long>(count), sum / static_cast<double>(std::min(count, window))});
  }
  return points;
}

}  // namespace pg::experiment
