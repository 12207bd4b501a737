#pragma once
// CSV of one midfielder's pass decisions, one row per decision, for studying what a policy does
// (how often it dribbles, how far forward it passes, how sure it was). Off unless asked for
// (learning option decision_log). Flushed per row, appended to when it exists.
//   cycle,options,action,receiver,passer_x,passer_y,target_x,target_y,probability,u1,u2,u3,u4,u5
// Positions are in the team's own frame (we attack +x); receiver is the uniform number (-1 unknown,
// the passer's own for a dribble); u1..u5 are the chosen action's heuristics.
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>

#include "common/geom/vector2.h"
#include "learning/heuristics.h"

namespace pg::learning {

struct DecisionLogRow {
  int cycle = 0;
  std::size_t options = 0;  // |A|: known teammates + self
  bool dribble = false;
  std::optional<int> receiver_unum;
  Vec2 passer{0.0, 0.0};
  Vec2 target{0.0, 0.0};
  double probability = 0.0;
  HeuristicValues chosen{};
};

class DecisionLog {
 public:
  static constexpr const char* kHeader =
      "cycle,options,action,receiver,passer_x,passer_y,target_x,target_y,probability,u1,u2,u3,u4,u5";

  // Opens for appending (writing the header into a new or empty file); throws std::runtime_error if the
  // file cannot be opened or already holds another header.
  explicit DecisionLog(const std::filesystem::path& path);

  void append(const DecisionLogRow& row);
  const std::filesystem::path& path() const { return path_; }

  static std::string formatRow(const DecisionLogRow& row);

 private:
  std::filesystem::path path_;
  std::ofstream out_;
};

}  // namespace pg::learning
