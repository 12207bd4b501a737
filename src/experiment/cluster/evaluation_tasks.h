#pragma once
// Evaluation games played as cluster tasks. Game K of a series is played alone, as a one-game series
// of its own in <series>/tasks/game_K (its own eval.csv, eval_settings.txt, weights copy and game
// folder), so that tasks running at once on different nodes never write the same file. Collecting
// moves each finished task into the series: its game folder to <series>/games/eval_K, then its row to
// <series>/eval.csv, so that the series looks exactly as if `experiment evaluate` had played it.
#include <filesystem>
#include <vector>

#include "experiment/series/evaluation_series.h"

namespace pg::experiment {

std::filesystem::path evaluationTaskFolder(const std::filesystem::path& series, int game);

// The one-game series of task `game`: the series' settings with another folder.
EvaluationConfig evaluationTask(const EvaluationConfig& series, int game);

// True when task `game` has its row (written after its game folder was complete).
bool evaluationTaskFinished(const EvaluationConfig& series, int game);

// Moves every finished task into the series and removes its folder; a task played with other
// settings than the series' is refused (std::runtime_error). Returns the games it moved. Safe to
// repeat after a kill at any point: a row is appended only after its game folder is in place.
std::vector<int> collectEvaluationTasks(const EvaluationConfig& series);

// Games of the series with neither a row in eval.csv nor a finished task, in order.
std::vector<int> missingEvaluationGames(const EvaluationConfig& series);

}  // namespace pg::experiment
