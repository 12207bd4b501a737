#pragma once
// The per-midfielder episode logs the players write (episodes/mf_<unum>.csv) and what the figures need.
#include <array>
#include <filesystem>
#include <map>
#include <vector>

namespace pg::experiment {

struct EpisodeRow {
  long episode = 0;
  long begin = 0;
  long end = 0;
  long length = 0;
  double reward = 0.0;
  int decisions = 0;
  std::array<double, 5> weights{};  // w1..w5 after the episode's update
};

// Reads columns episode,begin,end,L,r,decisions,w1..w5 (found by header name; positional when the file
// has no header). A torn last line is skipped; a malformed line elsewhere throws std::runtime_error.
std::vector<EpisodeRow> readEpisodeLog(const std::filesystem::path& file);

// All mf_<unum>.csv files of a directory, by uniform number.
std::map<int, std::filesystem::path> findEpisodeLogs(const std::filesystem::path& dir);

struct SeriesPoint {
  long episode_count = 0;  // 1-based position of the episode in the log
  double value = 0.0;
};

// r50: the mean of the last `window` values at every episode count from `window` on. A log shorter
// than the window yields the running mean of what there is, so short runs still draw a curve.
std::vector<SeriesPoint> trailingMean(const std::vector<double>& values, std::size_t window = 50);

}  // namespace pg::experiment
