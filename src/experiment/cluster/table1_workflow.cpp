#include "experiment/cluster/table1_workflow.h"

#include "experiment/cluster/evaluation_tasks.h"

namespace pg::experiment {

std::vector<std::string> appendTable1Jobs(Workflow& workflow, const Table1Plan& plan,
                                          const std::vector<std::string>& table1_args, const std::string& prefix,
                                          bool with_report) {
  const auto command = [&](std::initializer_list<std::string> part) {
    std::vector<std::string> words{"table1"};
    words.insert(words.end(), table1_args.begin(), table1_args.end());
    words.insert(words.end(), part);
    return words;
  };
  std::vector<std::string> keys;
  const std::string learning_key = prefix + "learning";
  const bool learning = !missingLearningGames(plan.learning).empty();
  if (learning) {
    WorkflowJob job;
    job.key = learning_key;
    job.description = "the " + std::to_string(plan.learning.games) + " learning games of " + plan.learning.out.string() +
                      ", one after another";
    job.command = command({"--part", "learning"});
    workflow.jobs.push_back(job);
    keys.push_back(job.key);
  }
  for (const auto& planned : plan.evaluations) {
    const auto missing = missingEvaluationGames(planned.evaluation);
    if (missing.empty()) continue;
    WorkflowJob job;
    job.key = prefix + "eval-" + std::to_string(planned.n);
    job.description = "evaluation games of N = " + std::to_string(planned.n) + " in " +
                      planned.evaluation.out.string() + ", one game per task (the task id is the game)";
    job.command = command({"--part", "evaluation", "--eval-n", std::to_string(planned.n), "--eval-game",
                           kArrayTaskArgument});
    job.array = missing;
    if (planned.n > 0 && learning) job.after_ok = {learning_key};
    workflow.jobs.push_back(job);
    keys.push_back(job.key);
  }
  if (with_report) {
    WorkflowJob job;
    job.key = prefix + "report";
    job.description = "the report of " + plan.learning.out.string() + " (table1.md, table1.csv, figures)";
    job.command = command({"--part", "report"});
    job.after_any = keys;
    workflow.jobs.push_back(job);
    keys.push_back(job.key);
  }
  return keys;
}

Workflow table1Workflow(const Table1Plan& plan, const std::vector<std::string>& table1_args) {
  Workflow workflow;
  workflow.name = plan.learning.out.filename().string();
  workflow.folder = plan.learning.out / "slurm";
  appendTable1Jobs(workflow, plan, table1_args, "", true);
  return workflow;
}

std::string gameList(const std::vector<int>& games) {
  std::string list = arraySpec(games);
  for (std::size_t at = list.find(','); at != std::string::npos; at = list.find(',', at + 2)) list.insert(at + 1, " ");
  return list;
}

std::vector<std::string> missingTable1Games(const Table1Plan& plan, const std::filesystem::path& logs,
                                            const std::string& prefix) {
  std::vector<std::string> missing;
  if (const auto games = missingLearningGames(plan.learning); !games.empty())
    missing.push_back("learning games " + gameList(games) + " (" + (logs / (prefix + "learning-*.out")).string() + ")");
  for (const auto& planned : plan.evaluations)
    if (const auto games = missingEvaluationGames(planned.evaluation); !games.empty())
      missing.push_back("N = " + std::to_string(planned.n) + ": evaluation games " + gameList(games) + " (" +
                        (logs / (prefix + "eval-" + std::to_string(planned.n) + "-*_K.out")).string() +
                        ", K the game)");
  return missing;
}

}  // namespace pg::experiment
