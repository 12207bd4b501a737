#include "experiment/cluster/evaluation_tasks.h"

#include <stdexcept>
#include <string>

#include "experiment/results/results_file.h"
#include "experiment/series/series_settings.h"
#include "experiment/util/files.h"

namespace pg::experiment {
namespace fs = std::filesystem;
namespace {

std::vector<GameRecord> taskRows(const EvaluationConfig& series, int game) {
  const fs::path csv = evaluationResults(evaluationTaskFolder(series.out, game));
  if (!fs::exists(csv)) return {};
  return loadResults(csv, evaluationCsvHeader()).records;
}

}  // namespace

fs::path evaluationTaskFolder(const fs::path& series, int game) {
  return series / "tasks" / ("game_" + std::to_string(game));
}

EvaluationConfig evaluationTask(const EvaluationConfig& series, int game) {
  EvaluationConfig task = series;
  task.out = evaluationTaskFolder(series.out, game);
  task.only_game = game;
  task.jobs = 1;
  task.slots = nullptr;
  return task;
}

bool evaluationTaskFinished(const EvaluationConfig& series, int game) {
  for (const auto& row : taskRows(series, game))
    if (row.game == game) return true;
  return false;
}

std::vector<int> collectEvaluationTasks(const EvaluationConfig& series) {
  std::vector<int> finished;
  for (int game = 1; game <= series.games; ++game)
    if (evaluationTaskFinished(series, game)) finished.push_back(game);
  if (finished.empty()) return {};
  // The series folder as `experiment evaluate` leaves it: its settings and its copy of the weights.
  fs::create_directories(series.out);
  const std::string settings = evaluationSettingsText(series);
  checkSettingsFile(series.out / "eval_settings.txt", settings);
  prepareEvaluatedTeam(series);
  ResultsWriter writer(evaluationResults(series.out), evaluationCsvHeader());
  for (const int game : finished) {
    const fs::path task = evaluationTaskFolder(series.out, game);
    if (readTextFile(task / "eval_settings.txt") != settings)
      throw std::runtime_error("cluster task " + task.string() + " was played with other settings than " +
                               (series.out / "eval_settings.txt").string() + "; remove it to play it again");
    const fs::path from = gameFolder(task, "eval", game);
    const fs::path to = gameFolder(series.out, "eval", game);
    if (fs::exists(from)) {
      fs::create_directories(to.parent_path());
      fs::remove_all(to);
      fs::rename(from, to);
    }
    if (!hasGame(writer.existing(), game))
      for (const auto& row : taskRows(series, game))
        if (row.game == game) writer.append(row);
    fs::remove_all(task);
  }
  std::error_code error;
  fs::remove(series.out / "tasks", error);  // only when empty: unfinished tasks stay
  return finished;
}

std::vector<int> missingEvaluationGames(const EvaluationConfig& series) {
  const fs::path csv = evaluationResults(series.out);
  const LoadedResults done = fs::exists(csv) ? loadResults(csv, evaluationCsvHeader()) : LoadedResults{};
  std::vector<int> missing;
  for (int game = 1; game <= series.games; ++game)
    if (!hasGame(done, game) && !evaluationTaskFinished(series, game)) missing.push_back(game);
  return missing;
}

}  // namespace pg::experiment
