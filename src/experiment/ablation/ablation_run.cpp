#include "experiment/ablation/ablation_run.h"

#include <sstream>

#include "experiment/ablation/ablation_report.h"
#include "experiment/ablation/ablation_variants.h"
#include "experiment/report/run_report.h"
#include "experiment/series/evaluation_series.h"
#include "experiment/series/learning_series.h"
#include "experiment/series/table1_series.h"
#include "experiment/util/files.h"

namespace pg::experiment {
namespace fs = std::filesystem;

fs::path variantFolder(const fs::path& out, const std::string& id) { return out / "variants" / id; }

namespace {

std::vector<AblationVariant> variantsOf(const AblationConfig& config) {
  return ablationVariants(config.profile_name, readTextFile(config.profile_file), config.other_name,
                          readTextFile(config.other_file));
}

EvaluationConfig evaluation(const AblationConfig& config, const GameSettings& game, const fs::path& dir,
                            std::optional<fs::path> weights) {
  EvaluationConfig e;
  e.out = dir;
  e.weights = std::move(weights);
  e.games = config.games_eval;
  e.jobs = config.jobs;
  e.seed = config.seed;
  e.game = game;
  return e;
}

void runVariant(const AblationConfig& config, const AblationVariant& v, PortAllocator& ports, std::ostream& log,
                const std::string& label) {
  const fs::path dir = variantFolder(config.out, v.id);
  fs::create_directories(dir);
  // The variant's profile is part of its settings: a resumed ablation must play the same one.
  checkSettingsFile(dir / "profile.conf", v.profile_text);
  GameSettings game = config.game;
  game.profile = dir / "profile.conf";

  LearningConfig learning;
  learning.out = dir;
  learning.games = config.games_learn;
  learning.seed = config.seed;
  learning.checkpoints = {config.checkpoint};
  learning.reward_baseline = v.reward_baseline;
  learning.reward = config.reward;
  learning.game = game;
  std::vector<PlannedEvaluation> evaluations;
  if (!v.same_n0_as) evaluations.push_back({0, evaluation(config, game, evaluationFolder(dir, 0), std::nullopt)});
  evaluations.push_back({config.checkpoint, evaluation(config, game, evaluationFolder(dir, config.checkpoint),
                                                       LearningLayout(dir).checkpoint(config.checkpoint))});
  // As in table1: with jobs > 1 the random-pass games (N = 0) run beside the learning games.
  runTable1Games(learning, evaluations, config.jobs, ports, log, "ablation: " + label);
}

}  // namespace

std::vector<fs::path> runAblation(const AblationConfig& config, PortAllocator& ports, std::ostream& log) {
  fs::create_directories(config.out);
  const auto variants = variantsOf(config);
  std::ostringstream settings;
  settings << "profile " << config.profile_name << "\nagainst " << config.other_name << "\ngames_learn "
           << config.games_learn << "\ngames_eval " << config.games_eval << "\ncheckpoint " << config.checkpoint
           << "\nseed " << config.seed << "\nhalf_time " << config.game.half_time.value_or(0.0) << "\n";
  if (!config.reward.empty()) settings << "reward " << config.reward << "\n";
  checkSettingsFile(config.out / "ablation_settings.txt", settings.str());
  for (std::size_t k = 0; k < variants.size(); ++k) {
    const std::string label =
        "variant " + std::to_string(k + 1) + " of " + std::to_string(variants.size()) + " (" + variants[k].id + ")";
    runVariant(config, variants[k], ports, log, label);
    // The table grows with every finished variant, so a long ablation can be read as it goes.
    writeAblationReport(config.out, variants, config.checkpoint);
  }
  return writeAblationReport(config.out, variants, config.checkpoint);
}

}  // namespace pg::experiment
