#include <algorithm>
#include <iterator>
#include <stdexcept>

#include "learning/reward_rule.h"

namespace pg::learning {
namespace {

struct Registration {
  const char* name;
  std::unique_ptr<RewardRule> (*make)();
};

// One line per rule. The first is the default (kDefaultReward).
constexpr Registration kRules[] = {
    {"inverse_length", makeInverseLengthReward},
    {"remaining_length", makeRemainingLengthReward},
    {"territory", makeTerritoryReward},
    {"goal", makeGoalReward},
};

}  // namespace

double episodeReward(const RewardRule& rule, const EpisodeFacts& facts, std::span<const double> decision_rewards) {
  if (decision_rewards.empty()) return rule.decisionReward(facts, facts.episode.begin);
  const double first = decision_rewards.front();
  if (std::all_of(decision_rewards.begin(), decision_rewards.end(), [&](double r) { return r == first; }))
    return first;
  double sum = 0.0;
  for (const double r : decision_rewards) sum += r;
  return sum / static_cast<double>(decision_rewards.size());
}

std::vector<std::string> rewardRuleNames() {
  std::vector<std::string> names;
  for (const Registration& r : kRules) names.emplace_back(r.name);
  return names;
}

bool isRewardRule(std::string_view name) {
  for (const Registration& r : kRules)
    if (name == r.name) return true;
  return false;
}

std::unique_ptr<RewardRule> makeRewardRule(std::string_view name) {
  for (const Registration& r : kRules)
    if (name == r.name) return r.make();
  std::string message = "unknown reward '";
  message.append(name).append("' (known:");
  for (std::size_t i = 0; i < std::size(kRules); ++i) message.append(i == 0 ? " " : ", ").append(kRules[i].name);
  throw std::invalid_argument(message.append(")"));
}

}  // namespace pg::learning
