#pragma once
// `experiment policies`: a map of the policy class. Every policy (policy_set.h) is evaluated greedy,
// all four midfielders with the same weights, against the random-pass team, in a folder of its own
// that is an evaluation series (DIR/policies/NAME/eval.csv, games/, weights/). Every policy plays the
// same game seeds (evaluation game k gets seed + 100000 + k, its sides by k), so that the policies
// are compared game by game with the random-pass row. Resumable as every series: a rerun plays only
// the games without a row; a policy whose weights changed under the same name is refused.
// One game is one unit: policyEvaluation() gives the series of a policy, whose game k is
// seriesGameSpec(..., k, evaluationSeed(seed, k), ...) as in `experiment evaluate`.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <ostream>
#include <vector>

#include "experiment/policies/policy_set.h"
#include "experiment/run/port_allocator.h"
#include "experiment/series/evaluation_series.h"

namespace pg::experiment {

struct PolicyMapConfig : GreedyPlay {
  std::filesystem::path out;
  std::vector<PolicySpec> policies;  // policySet(): the random-pass row first
};

// DIR/policies/NAME
std::filesystem::path policyFolder(const std::filesystem::path& out, const std::string& name);

// The evaluation series of one policy; writes its weights folder (DIR/policies/NAME/source_weights)
// and pins what the policy is in DIR/policies/NAME/policy.txt (a change is an error).
EvaluationConfig policyEvaluation(const PolicyMapConfig& config, const PolicySpec& policy);

// Collects the games cluster tasks played (cluster/evaluation_tasks.h), plays what is missing, policy after policy, then writes policies.md and policies.csv (also after
// every policy, so the map can be read as it grows). Returns the files written.
std::vector<std::filesystem::path> runPolicyMap(const PolicyMapConfig& config, PortAllocator& ports,
                                                std::ostream& log);

}  // namespace pg::experiment
