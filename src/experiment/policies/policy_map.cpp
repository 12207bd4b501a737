#include "experiment/policies/policy_map.h"

#include <algorithm>
#include <sstream>

#include "experiment/cluster/evaluation_tasks.h"
#include "experiment/policies/policy_map_report.h"
#include "experiment/util/files.h"

namespace pg::experiment {
namespace fs = std::filesystem;

fs::path policyFolder(const fs::path& out, const std::string& name) { return out / "policies" / name; }

namespace {

// What the policy is, with the content of a --from folder's weights files: evaluating other weights
// under the same name would mix two policies in one row.
std::string policySettings(const PolicySpec& policy) {
  std::ostringstream text;
  text << describePolicy(policy) << "\n";
  if (policy.from) {
    if (!fs::is_directory(*policy.from))
      throw std::runtime_error("--from " + policy.from->string() + ": no such weights folder");
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(*policy.from))
      if (entry.path().extension() == ".weights") files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    for (const auto& file : files) text << "# " << file.filename().string() << "\n" << readTextFile(file);
  }
  return text.str();
}

}  // namespace

EvaluationConfig policyEvaluation(const PolicyMapConfig& config, const PolicySpec& policy) {
  const fs::path dir = policyFolder(config.out, policy.name);
  fs::create_directories(dir);
  checkSettingsFile(dir / "policy.txt", policySettings(policy));
  EvaluationConfig e;
  static_cast<GreedyPlay&>(e) = config;  // every policy plays the map's games, seeds and temperature
  e.out = dir;
  if (policy.from) {
    e.weights = policy.from;
  } else if (!policy.isRandom()) {
    const fs::path weights = dir / "source_weights";
    writePolicyWeights(weights, *policy.weights);
    e.weights = weights;
  }
  // w = 0 is the random-pass team itself (policy random), exactly the N = 0 team of table1.
  return e;
}

std::vector<fs::path> runPolicyMap(const PolicyMapConfig& config, PortAllocator& ports, std::ostream& log) {
  fs::create_directories(config.out);
  std::vector<EvaluationConfig> series;
  for (const PolicySpec& policy : config.policies) {
    series.push_back(policyEvaluation(config, policy));
    // Games a cluster played count here too (experiment submit policies), so a map can be finished here.
    if (const auto moved = collectEvaluationTasks(series.back()); !moved.empty())
      log << "policies: " << moved.size() << " games of " << policy.name << " collected from "
          << (series.back().out / "tasks").string() << "\n";
  }
  std::string failed;
  for (std::size_t k = 0; k < series.size(); ++k) {
    log << "policies: policy " << k + 1 << " of " << series.size() << " (" << config.policies[k].name << ", "
        << describePolicy(config.policies[k]) << "), " << config.games << " games\n";
    try {
      runEvaluation(series[k], ports, log);
    } catch (const GameError& e) {
      // A game that failed twice costs its own row a game, not the other policies their games.
      log << "policies: " << config.policies[k].name << ": " << e.what() << "\n";
      failed += (failed.empty() ? "" : ", ") + config.policies[k].name;
    }
    writePolicyMapReport(config.out, config.policies);
  }
  const auto written = writePolicyMapReport(config.out, config.policies);
  if (!failed.empty())
    throw GameError("some games of " + failed + " failed (see their server.log); run the command again to play them");
  return written;
}

}  // namespace pg::experiment
