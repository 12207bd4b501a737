#pragma once
// What the evaluated midfielders actually chose, from the decision logs of an evaluation series: how
// often they dribbled, how many passes went forward or back to the goalkeeper, how far forward a pass
// went on average and how sure the policy was. It is what explains a Table 1 row.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace pg::experiment {

struct PolicyBehaviour {
  int games = 0;  // games with at least one decision log
  long decisions = 0;
  long dribbles = 0;
  long passes = 0;
  long forward_passes = 0;     // target x > passer x (own frame)
  long backward_passes = 0;    // target x < passer x (goalkeeper passes are mostly among them)
  long goalkeeper_passes = 0;  // receiver number 1
  double advance_sum = 0.0;    // sum over passes of target x - passer x
  double length_sum = 0.0;     // sum over passes of |target - passer|
  double probability_sum = 0.0;  // sum over decisions of pi(chosen)
};

// Reads <eval_dir>/games/*/decisions/mf_*.csv. Throws std::runtime_error for a malformed log.
PolicyBehaviour summarizeDecisions(const std::filesystem::path& eval_dir);

// The same summary for one game folder (<game_dir>/decisions/mf_*.csv).
PolicyBehaviour summarizeGameDecisions(const std::filesystem::path& game_dir);

// A markdown table, one row per N; rows without decisions say so.
std::string policyBehaviourMarkdown(const std::map<int, PolicyBehaviour>& by_n);

struct BehaviourFigure {
  std::vector<std::filesystem::path> written;  // the CSV, and the PNG when gnuplot could draw it
  std::vector<std::string> notes;
};

// How the learning midfielders' choices changed over the learning games (games/learn_NNN/decisions):
// <figure_dir>/learning_behaviour.csv (game, decisions, dribble, forward and goalkeeper shares, mean
// pass gain) and `png` (the three shares in % against the game).
BehaviourFigure drawLearningBehaviour(const std::filesystem::path& run, const std::filesystem::path& figure_dir,
                                      const std::filesystem::path& png);

}  // namespace pg::experiment
