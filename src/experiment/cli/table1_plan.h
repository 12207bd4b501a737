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

// Learning games 1..G without a row in learn.csv, in order.
std::vector<int> missingLearningGames(const LearningConfig& learning);

}  // namespace pg::experiment
