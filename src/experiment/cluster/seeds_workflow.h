#pragma once
// `table1 --seeds 1,2,3` as a workflow of cluster jobs, in OUT/slurm: for every seed S the jobs of its
// table1 run OUT/seed_S (table1_workflow.h, keys prefixed "seedS-", each running
// `experiment table1 ARGS --part-seed S --part ...` with the user's own ARGS, --seeds included), then
//   seedS-report   --part report --part-seed S, after that seed's jobs however they ended: the seed's
//                  table1.md, table1.csv and figures, or a failure naming what is missing
//   seeds-report   --part report, after every other job however it ended: the combined seeds.md,
//                  seeds.csv and fig3_seeds.png, or a failure naming what is missing in every seed
// Each seed's run is seedCommand(): the folder and base seed of a local `table1 --seeds`, so the jobs
// play the local run's games. Submitted again, a seed gets jobs only for what is missing, and its
// report job only if it had some or has no table1.md yet.
#include <string>
#include <vector>

#include "experiment/cli/command_line.h"
#include "experiment/cluster/workflow.h"

namespace pg::experiment {

Workflow seedsWorkflow(const Table1Command& c, const std::vector<std::string>& table1_args);

// The key prefix of seed S's jobs: "seedS-".
std::string seedJobPrefix(int seed);

}  // namespace pg::experiment
