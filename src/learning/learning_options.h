#pragma once
// The learning settings, their defaults (conf/learning.conf holds the same values) and a parser for
// the conf format: one "name = value" per line, '#' starts a comment, blank lines ignored. Errors name
// the source and line. The player exposes them as --policy --weights --temperature --learning-rate
// --episode-log (see applyLearningOption).
#include <cstddef>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

#include "learning/reward_baseline.h"

namespace pg::learning {

// learn: sample with T = temperature and update w; greedy: loaded w, T = greedy_temperature, no
// update; random: w fixed at 0 (uniform choice), no update, no weights file.
enum class PolicyMode { Learn, Greedy, Random };

std::string_view toString(PolicyMode mode);
PolicyMode parsePolicyMode(std::string_view text);  // throws LearningOptionsError

// none: r as in the paper's eq. 6; running_mean: r - b (reward_baseline.h).
std::string_view toString(RewardBaseline baseline);
RewardBaseline parseRewardBaseline(std::string_view text);  // throws LearningOptionsError

struct LearningOptions {
  PolicyMode policy = PolicyMode::Learn;
  std::filesystem::path weights_dir = "weights";
  double temperature = 10.0;          // T while learning
  double greedy_temperature = 0.01;   // T of the greedy (evaluation) policy
  double learning_rate = 0.1;         // epsilon
  RewardBaseline reward_baseline = RewardBaseline::None;  // the paper's rule
  // The reward rule's name (reward_rule.h): inverse_length (the paper's -1/L), remaining_length,
  // territory or goal.
  std::string reward = "inverse_length";
  // Episode CSV; "{unum}" is replaced by the midfielder's number; "none": no log; empty: in learn
  // mode <weights_dir>/midfielder_{unum}_episodes.csv, in greedy and random mode no log.
  std::string episode_log;
  std::size_t save_every_episodes = 50;  // 0: save at game end only
  // Decision CSV (one row per pass decision); "{unum}" is replaced; empty or "none": no log.
  std::string decision_log;
};

class LearningOptionsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Sets one option by its conf name (policy, weights_dir, temperature, greedy_temperature,
// learning_rate, reward_baseline, reward, episode_log, save_every_episodes, decision_log); throws
// LearningOptionsError for an unknown name or a bad value (T <= 0, eps < 0, non-numbers, a
// reward_baseline other than none or running_mean, a reward that is no registered rule).
void applyLearningOption(LearningOptions& options, std::string_view name, std::string_view value);

// Parses conf text on top of `base`; `source` names the text in errors ("learning.conf:7: ...").
LearningOptions parseLearningConf(std::string_view text, std::string_view source,
                                  LearningOptions base = {});
LearningOptions loadLearningConf(const std::filesystem::path& path, LearningOptions base = {});

// The episode log path for midfielder `unum` (empty path: no log).
std::filesystem::path episodeLogPath(const LearningOptions& options, int unum);
// The decision log path for midfielder `unum` (empty path: no log).
std::filesystem::path decisionLogPath(const LearningOptions& options, int unum);

}  // namespace pg::learning
