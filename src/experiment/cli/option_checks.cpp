#include "experiment/cli/option_checks.h"

#include <stdexcept>

#include "experiment/cli/command_line.h"
#include "experiment/series/profile_file.h"
#include "learning/reward_rule.h"

namespace pg::experiment::cli {

void requirePositive(int value, const char* option) {
  if (value < 1) throw ParseFailure{std::string(option) + " must be at least 1"};
}

std::optional<double> positiveIfGiven(double value, const char* option) {
  if (value < 0.0) throw ParseFailure{std::string(option) + " must be positive"};
  if (value > 0.0) return value;
  return std::nullopt;
}

void requireRewardRule(const std::string& reward) {
  if (reward.empty() || learning::isRewardRule(reward)) return;
  std::string known;
  for (const auto& name : learning::rewardRuleNames()) known += (known.empty() ? "" : ", ") + name;
  throw ParseFailure{"--reward must be one of " + known};
}

void requireRewardBaseline(const std::string& baseline) {
  if (!baseline.empty() && !validRewardBaseline(baseline))
    throw ParseFailure{"--reward-baseline must be none or running_mean"};
}

std::vector<int> checkpointsOrFail(const std::string& text) {
  const auto list = parseCheckpointList(text);
  if (!list || list->empty()) throw ParseFailure{"--checkpoints needs increasing non-negative numbers like 0,5,10"};
  return *list;
}

void requireCheckpointsWithin(const std::vector<int>& checkpoints, int games, const char* games_option) {
  if (checkpoints.back() > games)
    throw ParseFailure{std::string("--checkpoints must not exceed ") + games_option + " (" + std::to_string(games) +
                       ")"};
}

std::vector<int> seedsOrFail(const std::string& text) {
  const auto list = parseSeedList(text);
  if (!list) throw ParseFailure{"--seeds needs distinct positive numbers like 1,2,3"};
  return *list;
}

void requireGameWithin(int game, int games, const char* games_option) {
  if (game < 1 || game > games) throw ParseFailure{std::string("--eval-game must lie in 1..") + games_option};
}

std::filesystem::path confFileOrFail(ConfFileLookup lookup, const std::string& name_or_file,
                                     const std::filesystem::path& root) {
  try {
    return lookup(name_or_file, root);
  } catch (const std::runtime_error& e) {
    throw ParseFailure{e.what()};
  }
}

}  // namespace pg::experiment::cli
