#pragma once
// The evaluation experiment: a team with fixed weights and a low temperature (or the random-pass
// team itself, for N = 0) against the random-pass team, sides alternating, games in parallel when
// asked. Resumable: games with a row in eval.csv are not played again.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <ostream>
#include <vector>

#include "experiment/results/results_file.h"
#include "experiment/run/game_slots.h"
#include "experiment/series/series_settings.h"

namespace pg::experiment {

// What a greedy evaluation series plays: how many games, how many at once, the seed base, the
// temperature and the game settings. `experiment evaluate` and `experiment policies` take it from the
// command line and hand it on to every series they run (slicing assignment), so it is held once.
struct GreedyPlay {
  int games = 30;
  int jobs = 1;
  std::uint64_t seed = 1;
  std::optional<double> temperature;  // greedy T; none: the player's default (0.01)
  GameSettings game;
};

struct EvaluationConfig : GreedyPlay {
  std::filesystem::path out;                   // e.g. runs/NAME/eval/10
  std::optional<std::filesystem::path> weights; // none: the evaluated team passes at random
  // Shared with series that play at the same time (each game holds one); none: `jobs` alone decide.
  GameSlots* slots = nullptr;
  // Only this game of the series (a cluster task plays one game in a folder of its own); none: all.
  std::optional<int> only_game;
};

std::string evaluationCsvHeader();
inline std::filesystem::path evaluationResults(const std::filesystem::path& out) { return out / "eval.csv"; }

// The evaluated team's setup in `out` (copies the weights into out/weights so that nothing the
// players do can change the checkpoint; writes out/learning.conf for a non-default temperature).
TeamSetup prepareEvaluatedTeam(const EvaluationConfig& config);
TeamSetup randomPassTeam();

// What eval_settings.txt pins (weights, seed, temperature, half time, profile): a resume, or a cluster
// task's game moved into the series, must have been played with exactly these.
std::string evaluationSettingsText(const EvaluationConfig& config);

// Plays the missing games; returns all results sorted by game. Throws GameInterrupted, or GameError
// after the other games were played when some game failed on every attempt.
std::vector<GameRecord> runEvaluation(const EvaluationConfig& config, PortAllocator& ports, std::ostream& log);

}  // namespace pg::experiment
