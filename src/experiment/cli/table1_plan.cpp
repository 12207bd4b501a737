#include "experiment/cli/table1_plan.h"

#include <algorithm>

#include "experiment/report/run_report.h"
#include "experiment/results/results_file.h"
#include "experiment/seeds/seed_runs.h"

namespace pg::experiment {
namespace fs = std::filesystem;

const PlannedEvaluation* Table1Plan::evaluationOf(int n) const {
  for (const auto& planned : evaluations)
    if (planned.n == n) return &planned;
  return nullptr;
}

Table1Plan table1Plan(const Table1Command& c) {
  Table1Plan plan;
  LearningConfig& learning = plan.learning;
  learning.out = c.out;
  learning.games = c.games_learn;
  learning.seed = c.seed;
  learning.checkpoints.clear();
  std::copy_if(c.checkpoints.begin(), c.checkpoints.end(), std::back_inserter(learning.checkpoints),
               [](int n) { return n > 0; });
  learning.game = c.game;
  learning.reward_baseline = c.reward_baseline;
  learning.reward = c.reward;
  for (const int n : c.checkpoints) {
    EvaluationConfig e;
    e.game = c.game;
    if (n > 0) e.weights = LearningLayout(c.out).checkpoint(n);
    e.out = evaluationFolder(c.out, n);
    e.games = c.games_eval;
    e.jobs = c.jobs;
    e.seed = c.seed;
    e.temperature = c.eval_temperature;
    plan.evaluations.push_back({n, e});
  }
  return plan;
}

Table1Command seedCommand(const Table1Command& c, int seed) {
  Table1Command one = c;
  one.seeds.clear();
  one.part_seed = 0;
  one.out = seedFolder(c.out, seed);
  one.seed = seedBase(seed);
  return one;
}

std::vector<int> missingLearningGames(const LearningConfig& learning) {
  const fs::path csv = LearningLayout(learning.out).results();
  const LoadedResults done = fs::exists(csv) ? loadResults(csv, learningCsvHeader()) : LoadedResults{};
  std::vector<int> missing;
  for (int game = 1; game <= learning.games; ++game)
    if (!hasGame(done, game)) missing.push_back(game);
  return missing;
}

}  // namespace pg::experiment
