#pragma once
// The midfielders' decision logs that evaluation games write (games/eval_NNN/decisions/mf_<unum>.csv,
// one row per pass decision, see src/learning/decision_log.h), read back for the report.
#include <array>
#include <filesystem>
#include <vector>

#include "common/geom/vector2.h"

namespace pg::experiment {

struct DecisionRow {
  int cycle = 0;
  bool dribble = false;
  int receiver = -1;  // uniform number; -1 when the passer did not know it
  Vec2 passer{0.0, 0.0};
  Vec2 target{0.0, 0.0};  // own frame: + x is towards the opponent goal
  double probability = 0.0;
  std::array<double, 5> heuristics{};  // U1..U5 of the chosen action
};

// Reads the columns by header name. A torn last line is skipped; a malformed line elsewhere or a
// missing column throws std::runtime_error naming the file.
std::vector<DecisionRow> readDecisionLog(const std::filesystem::path& file);

}  // namespace pg::experiment
