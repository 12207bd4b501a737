#pragma once
// CSV of one midfielder's pass decisions, one row per decision, for studying what a policy does
// (how often it dribbles, how far forward it passes, how sure it was). Off unless asked for
// (learning option decision_log). Flushed per row, appended to when it exists.
//   cycle,options,action,receiver,passer_x,passer_y,target_x,target_y,probability,u1,u2,u3,u4,u5
// Positions are in the team's own frame (we attack +x); receiver is the uniform number (-1 unknown,
// the passer's own for a dribble); u1..u5 are the chosen action's heuristics.
// Beside it, options/<same name> has every option of each decision (for the replay viewer's panel):
//   cycle,option,receiver,target_x,target_y,probability,chosen,u1,u2,u3,u4,u5
// one row per option in the policy's order (the teammates, then self last), chosen 1 for the taken one.
// The old file keeps its columns, so readers of it are unchanged.
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "common/geom/vector2.h"
#include "learning/heuristics.h"

namespace pg::learning {

// One action the passer could take at a decision: its receiver, pi and U1..U5.
struct DecisionOption {
  std::optional<int> receiver_unum;
  Vec2 target{0.0, 0.0};
  double probability = 0.0;
  bool chosen = false;
  HeuristicValues u{};
};

struct DecisionLogRow {
  int cycle = 0;
  std::size_t options = 0;  // |A|: known teammates + self
  bool dribble = false;
  std::optional<int> receiver_unum;
  Vec2 passer{0.0, 0.0};
  Vec2 target{0.0, 0.0};
  double probability = 0.0;
  HeuristicValues chosen{};
  std::vector<DecisionOption> all_options{};  // written to the options log when not empty
};

// options/<name> and episodes/<name> beside a decision log <dir>/<name>: the per-option rows and the
// episodes of the same game (EpisodeLog format), so a game's folder holds everything a replay shows.
std::filesystem::path decisionOptionsLogPath(const std::filesystem::path& decision_log);
std::filesystem::path decisionEpisodesLogPath(const std::filesystem::path& decision_log);

class DecisionLog {
 public:
  static constexpr const char* kHeader =
      "cycle,options,action,receiver,passer_x,passer_y,target_x,target_y,probability,u1,u2,u3,u4,u5";
  static constexpr const char* kOptionsHeader =
      "cycle,option,receiver,target_x,target_y,probability,chosen,u1,u2,u3,u4,u5";

  // Opens both files for appending (writing the header into a new or empty file); throws
  // std::runtime_error if a file cannot be opened or already holds another header.
  explicit DecisionLog(const std::filesystem::path& path);

  void append(const DecisionLogRow& row);
  const std::filesystem::path& path() const { return path_; }

  static std::string formatRow(const DecisionLogRow& row);
  static std::string formatOptionRow(int cycle, std::size_t index, const DecisionOption& option);

 private:
  std::filesystem::path path_;
  std::ofstream out_;
  std::ofstream options_out_;
};

}  // namespace pg::learning
