#pragma once
// CSV of one midfielder's episodes, one row per episode of our team, flushed per row so a killed run
// keeps every finished row; reopening appends (after checking the header) and continues the numbering.
//   episode,begin,end,L,r,decisions,w1,w2,w3,w4,w5
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <string>

#include "learning/boltzmann_policy.h"

namespace pg::learning {

struct EpisodeLogRow {
  long episode = 0;  // 1-based, continues across runs appending to the same file
  int begin = 0;
  int end = 0;
  int length = 0;
  double reward = 0.0;
  std::size_t decisions = 0;
  Weights weights{};  // after the update
};

class EpisodeLog {
 public:
  static constexpr const char* kHeader = "episode,begin,end,L,r,decisions,w1,w2,w3,w4,w5";

  // Opens for appending; throws std::runtime_error if the file cannot be opened or has another header.
  explicit EpisodeLog(const std::filesystem::path& path);

  // Writes a row numbered nextEpisode() and flushes it.
  void append(int begin, int end, double reward, std::size_t decisions, const Weights& weights);
  long nextEpisode() const { return next_episode_; }
  const std::filesystem::path& path() const { return path_; }

  static std::string formatRow(const EpisodeLogRow& row);
  // Throws std::runtime_error for a malformed row.
  static EpisodeLogRow parseRow(const std::string& line);

 private:
  std::filesystem::path path_;
  std::ofstream out_;
  long next_episode_ = 1;
};

}  // namespace pg::learning
