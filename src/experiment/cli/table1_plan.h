#pragma once
// The series a table1 command stands for: its learning series and an evaluation series per N. Both
// the whole table1 and each of its cluster jobs play from this plan, so that they play the same games.
#include <vector>

#include "experiment/cli/command_line.h"
#include "experiment/series/table1_series.h"

namespace pg::experiment {

struct Table1Plan {
  LearningConfig learning;
  std::vector<PlannedEvaluation> evaluations;  // in the order of --checkpoints
  const PlannedEvaluation* evaluationOf(int n) const;
};

Table1Plan table1Plan(const Table1Command& c);

// Seed S of a `table1 --seeds` command as the one-seed table1 it runs: OUT/seed_S, base seed
// seedBase(S) (seeds/seed_runs.h), the rest unchanged. The local run and the cluster jobs of a seed
// both play from this, so that they play the same games.
Table1Command seedCommand(const Table1Command& c, int seed);

// Learning games 1..G without a row in learn.csv, in order.
std::vector<int> missingLearningGames(const LearningConfig& learning);

}  // namespace pg::experiment
