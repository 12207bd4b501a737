#pragma once
// Which choices kept the ball during learning: every decision of the learning games is matched with
// the episode of ours it was made in (same midfielder, same game), and its reward r = -1/L. The
// REINFORCE update moves w_j by eps * r * (U_j(a) - E_pi[U_j]) / T summed over the decisions, and
// r < 0 always, so over many episodes w_j grows when choices with a higher U_j come with a higher r
// (a longer possession): the correlation of the chosen U_j with r shows where the weights go and why.
#include <array>
#include <filesystem>
#include <string>

namespace pg::experiment {

struct RewardGroup {
  long count = 0;
  double reward_sum = 0.0;
  double length_sum = 0.0;  // L
};

struct ChoiceRewards {
  long matched = 0;    // decisions inside an episode of ours with decisions (the learned ones)
  long unmatched = 0;  // decisions in no such episode (a possession that never lasted five cycles)
  RewardGroup dribbles, forward_passes, backward_passes, goalkeeper_passes;
  std::array<double, 5> correlation{};  // Pearson correlation of the chosen U_j with r (0 if undefined)
};

// Reads <run>/games/learn_NNN/decisions/mf_U.csv and <run>/episodes/mf_U.csv (split into games where
// the cycle count starts again). Throws std::runtime_error for a malformed log.
ChoiceRewards analyseChoiceRewards(const std::filesystem::path& run);

std::string choiceRewardsMarkdown(const ChoiceRewards& c);

}  // namespace pg::experiment
