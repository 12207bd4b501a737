#pragma once
// The policies of `experiment policies`: fixed weight vectors (the same w for all four midfielders)
// or the weights folder of a learning run's checkpoint, each evaluated greedy against the random-pass
// team. The set the issue asks for by default: the five unit vectors, their negatives, all ones, and
// all zeros, which is the random-pass team itself (w = 0 makes the Boltzmann choice uniform).
#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace pg::experiment {

using PolicyWeights = std::array<double, 5>;

struct PolicySpec {
  std::string name;                                // folder name and table row: letters, digits, '_', '-', '.', '+'
  std::optional<PolicyWeights> weights;            // the same w for every midfielder
  std::optional<std::filesystem::path> from;       // a checkpoint folder with midfielder_<unum>.weights files
  bool isRandom() const;                           // no from and w = 0 (or no w at all)
};

// The name of the random-pass row, the baseline of the paired tests.
inline constexpr const char* kRandomPolicyName = "random";

// u1..u5, neg_u1..neg_u5, ones, random (in this order).
std::vector<PolicySpec> defaultPolicies();

// "NAME=w1,w2,w3,w4,w5"; throws std::invalid_argument with the reason.
PolicySpec parsePolicyOption(const std::string& text);
// "PATH" or "NAME=PATH"; the default name is "<run>-N<n>" from RUN/checkpoints/N (else the folder's name).
PolicySpec parseFromOption(const std::string& text);
bool validPolicyName(const std::string& name);

// The policies a command line asks for: the default set when no --policy was given, else the given
// ones; then the --from ones; the random-pass row always (first, as the baseline), duplicates refused.
// Throws std::invalid_argument for two policies of the same name.
std::vector<PolicySpec> policySet(std::vector<PolicySpec> given, std::vector<PolicySpec> from);

// What the policy is, for its settings file and the report ("w 0,0,0,1,0" / "from PATH").
std::string describePolicy(const PolicySpec& policy);

// Writes <dir>/midfielder_<unum>.weights with w for every field player (2..11), so that whichever
// numbers the formation makes midfielders find their file (a greedy player needs one).
void writePolicyWeights(const std::filesystem::path& dir, const PolicyWeights& w);

// The mean of w over the midfielder files of a weights folder (empty folder: nullopt).
std::optional<PolicyWeights> meanWeightsOf(const std::filesystem::path& dir);

}  // namespace pg::experiment
