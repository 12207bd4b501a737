#pragma once
// policies.md and policies.csv of `experiment policies`: one row per policy with its W-D-L, goals,
// win rate and Wilson interval, a paired sign test of its goal difference against the random-pass
// row game by game (the same seeds), what its midfielders chose and how long our possessions lasted.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "experiment/policies/policy_set.h"
#include "experiment/report/policy_behaviour.h"
#include "experiment/results/game_record.h"
#include "experiment/stats/win_statistics.h"

namespace pg::experiment {

// The sign test of one policy against the baseline over the games both played with the same seed:
// better / worse = games where the policy's goal difference is larger / smaller, ties dropped.
struct PairedComparison {
  int pairs = 0;
  int better = 0;
  int worse = 0;
  int ties = 0;
  std::optional<double> p_value;  // two-sided exact binomial (1/2), none without an untied pair
};

PairedComparison pairedSignTest(const std::vector<GameRecord>& policy, const std::vector<GameRecord>& baseline);

struct PolicyRow {
  std::string name;
  std::string description;              // "w 0,0,0,1,0" / "from PATH"
  std::optional<PolicyWeights> weights; // w, or the mean over a --from folder's files
  SeriesSummary summary;
  Interval win_interval;
  double mean_goal_difference = 0.0;
  std::optional<PairedComparison> against_random;  // none for the random row itself
  PolicyBehaviour behaviour;
  long episodes = 0;     // episode rows of the evaluated midfielders (each sees every episode of ours)
  double mean_length = 0.0;  // mean L over them
};

// Reads DIR/policies/NAME/ of every policy (missing games are simply not counted).
std::vector<PolicyRow> buildPolicyRows(const std::filesystem::path& out, const std::vector<PolicySpec>& policies);

std::string policyMapMarkdown(const std::vector<PolicyRow>& rows);
std::string policyMapCsv(const std::vector<PolicyRow>& rows);

// Writes DIR/policies.md and DIR/policies.csv; returns them.
std::vector<std::filesystem::path> writePolicyMapReport(const std::filesystem::path& out,
                                                        const std::vector<PolicySpec>& policies);

}  // namespace pg::experiment
