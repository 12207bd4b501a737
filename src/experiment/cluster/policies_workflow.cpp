#include "experiment/cluster/policies_workflow.h"

#include "experiment/cli/command_line.h"
#include "experiment/cluster/evaluation_tasks.h"
#include "experiment/cluster/table1_workflow.h"

namespace pg::experiment {
namespace fs = std::filesystem;

Workflow policiesWorkflow(const PolicyMapConfig& config, const std::vector<std::string>& policies_args) {
  Workflow workflow;
  workflow.name = config.out.filename().string();
  workflow.folder = config.out / "slurm";
  const auto command = [&](std::initializer_list<std::string> part) {
    std::vector<std::string> words{"policies"};
    words.insert(words.end(), policies_args.begin(), policies_args.end());
    words.insert(words.end(), part);
    return words;
  };
  WorkflowJob games;
  games.key = "games";
  games.description = "the games of the policy map " + config.out.string() +
                      ", one game per task (task (P - 1) x " + std::to_string(config.games) +
                      " + K: game K of the P-th policy)";
  games.command = command({"--part", "evaluation", "--eval-task", kArrayTaskArgument});
  for (std::size_t p = 0; p < config.policies.size(); ++p)
    for (const int game : missingEvaluationGames(policyEvaluation(config, config.policies[p])))
      games.array.push_back(policyTask(static_cast<int>(p) + 1, game, config.games));
  if (!games.array.empty()) workflow.jobs.push_back(games);
  WorkflowJob report;
  report.key = "report";
  report.description = "the report of the policy map " + config.out.string() + " (policies.md, policies.csv)";
  report.command = command({"--part", "report"});
  if (!games.array.empty()) report.after_any = {games.key};
  workflow.jobs.push_back(report);
  return workflow;
}

std::vector<std::string> missingPolicyMapGames(const PolicyMapConfig& config, const fs::path& logs) {
  std::vector<std::string> missing;
  for (std::size_t p = 0; p < config.policies.size(); ++p) {
    const auto games = missingEvaluationGames(policyEvaluation(config, config.policies[p]));
    if (games.empty()) continue;
    std::vector<int> tasks;
    for (const int game : games) tasks.push_back(policyTask(static_cast<int>(p) + 1, game, config.games));
    missing.push_back(config.policies[p].name + ": games " + gameList(games) + " (" +
                      (logs / "games-*_T.out").string() + ", T = " + gameList(tasks) + ")");
  }
  return missing;
}

}  // namespace pg::experiment
