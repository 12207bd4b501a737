#pragma once
// A table1 run as a workflow of cluster jobs, each one `experiment table1 ARGS --part ...` with the
// run's own command line, so that every job plays exactly the games the whole table1 would:
//   learning  --part learning: the learning games, one after another (only when some are missing)
//   eval-N    --part evaluation --eval-n N --eval-game {task}: an array, one task per missing game of N;
//             after the learning job succeeded (N = 0, the random-pass team, needs no checkpoint and
//             starts at once)
//   report    --part report, after all of them however they ended: collects the evaluation tasks and
//             writes table1.md, table1.csv and the figures, or fails naming every missing game
// A rerun of the same submit finds what is there and makes jobs only for what is missing.
//
// An experiment of several seeds, or of other series, adds its jobs with the same pieces:
// appendTable1Jobs once per seed's run (a key prefix each, without their reports), then its own
// report job after all of them.
#include <string>
#include <vector>

#include "experiment/cli/table1_plan.h"
#include "experiment/cluster/workflow.h"

namespace pg::experiment {

// Appends the learning and evaluation jobs of `plan` (keys prefixed by `prefix`) and, when
// `with_report`, its report job; returns the keys of the jobs it appended.
std::vector<std::string> appendTable1Jobs(Workflow& workflow, const Table1Plan& plan,
                                          const std::vector<std::string>& table1_args, const std::string& prefix,
                                          bool with_report);

// The whole workflow of one table1 run; its folder is RUN/slurm.
Workflow table1Workflow(const Table1Plan& plan, const std::vector<std::string>& table1_args);

// What a report job names when games are missing, one line per series ("learning games 2, 3 (LOG)",
// "N = 10: evaluation games 7 (LOG)"), LOG the output files in `logs` of the jobs keyed `prefix`...;
// empty when nothing is missing. Finished tasks count as played (collect them first to use them).
std::vector<std::string> missingTable1Games(const Table1Plan& plan, const std::filesystem::path& logs,
                                            const std::string& prefix);

// "2, 3, 5-7"
std::string gameList(const std::vector<int>& games);

}  // namespace pg::experiment
