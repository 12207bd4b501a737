#pragma once
// The games of table1: the learning series, then an evaluation series per N. An evaluation of N
// needs only the weights after learning game N, so with jobs > 1 the evaluations run beside the
// learning games: N = 0 (random-pass against random-pass) from the start, every other N as soon as
// its checkpoint exists. All games share `jobs` slots, so the machine never runs more than `jobs`
// at once and a slot the learning leaves is taken by an evaluation game at once. Each game is the
// same seeded game in either order (synch mode), so the results do not depend on jobs.
#include <ostream>
#include <string>
#include <vector>

#include "experiment/series/evaluation_series.h"
#include "experiment/series/learning_series.h"

namespace pg::experiment {

struct PlannedEvaluation {
  int n = 0;                    // learning games before it: its checkpoint (0: the random-pass team)
  EvaluationConfig evaluation;  // its weights are those of checkpoint n
};

// Plays every missing game; throws as the series do (a learning failure first). `heading` leads the
// lines that say which series starts ("table1: learning, 50 games"); an ablation variant is one too.
void runTable1Games(LearningConfig learning, std::vector<PlannedEvaluation> evaluations, int jobs,
                    PortAllocator& ports, std::ostream& log, const std::string& heading = "table1");

}  // namespace pg::experiment
