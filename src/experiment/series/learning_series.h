#pragma once
// The learning experiment: the learning team against the random-pass team, full games, sides
// alternating, weights kept after chosen games. Resumable: a rerun continues after the last game
// that has a row in learn.csv, with the weights and episode logs exactly as they were after it.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <ostream>
#include <vector>

#include "experiment/results/results_file.h"
#include "experiment/series/series_settings.h"

namespace pg::experiment {

struct LearningConfig {
  std::filesystem::path out;  // runs/NAME
  int games = 50;
  std::uint64_t seed = 1;
  std::vector<int> checkpoints = {5, 10, 30, 50};
  double temperature = 10.0;
  double learning_rate = 0.1;
  std::string reward_baseline;  // none | running_mean for the learners; empty: the player's default
  std::string reward;           // the learners' reward rule (--reward of the player); empty: its default
  GameSettings game;
  // Called after game k's row (and its checkpoint, if any) is written; also for the games an earlier
  // run finished, so that a resumed table1 knows at once which checkpoints exist.
  std::function<void(int games_done)> on_game_recorded;
};

// Folder layout of a learning run.
struct LearningLayout {
  explicit LearningLayout(const std::filesystem::path& out) : root(out) {}
  std::filesystem::path root;
  std::filesystem::path weights() const { return root / "weights"; }
  std::filesystem::path episodes() const { return root / "episodes"; }
  std::filesystem::path checkpoint(int games) const { return root / "checkpoints" / std::to_string(games); }
  std::filesystem::path results() const { return root / "learn.csv"; }
  std::filesystem::path snapshot() const { return root / "state" / "before_game"; }
};

std::string learningCsvHeader();

// The weights and episode logs as they were before game `game` started: taken before each game and
// put back when that game is replayed after a kill, so a half-played game leaves no trace.
void takeSnapshot(const LearningLayout& layout, int game);
// Restores the snapshot if it was taken before `game`; returns whether it did.
bool restoreSnapshot(const LearningLayout& layout, int game);

// Plays the missing games; returns the results of all games. Throws GameInterrupted or GameError.
std::vector<GameRecord> runLearning(const LearningConfig& config, PortAllocator& ports, std::ostream& log);

}  // namespace pg::experiment
