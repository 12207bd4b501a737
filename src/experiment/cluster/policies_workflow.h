#pragma once
// A policy map (`experiment policies`) as a workflow of cluster jobs in OUT/slurm, each one
// `experiment policies ARGS --part ...` with the user's own ARGS:
//   games    --part evaluation --eval-task {task}: one array, a task per missing game of any policy;
//            task (P - 1) * games + K is game K of the P-th policy (policyTask(); random is the first).
//            It plays as a one-game series in OUT/policies/NAME/tasks/game_K (cluster/evaluation_tasks.h)
//   report   --part report, after it however it ended: collects the tasks and writes policies.md and
//            policies.csv, or fails naming every missing game with its task's log
// Submitted again, the array has only the games still missing.
#include <filesystem>
#include <string>
#include <vector>

#include "experiment/cluster/workflow.h"
#include "experiment/policies/policy_map.h"

namespace pg::experiment {

// Writes what every policy's series needs before its games (policyEvaluation(): policy.txt, the
// weights), so that the tasks only read them.
Workflow policiesWorkflow(const PolicyMapConfig& config, const std::vector<std::string>& policies_args);

// One line per policy with games missing ("u4: games 2, 5 (LOG of task 14, 17)"); empty when
// nothing is missing. Finished tasks count as played (collect them first to use them).
std::vector<std::string> missingPolicyMapGames(const PolicyMapConfig& config, const std::filesystem::path& logs);

}  // namespace pg::experiment
