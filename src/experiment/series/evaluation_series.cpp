#include "experiment/series/evaluation_series.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <sstream>
#include <thread>

#include "experiment/run/interrupt.h"
#include "experiment/series/progress.h"
#include "experiment/util/files.h"

namespace pg::experiment {
namespace fs = std::filesystem;

std::string evaluationCsvHeader() { return csvHeader("evaluated_side"); }

TeamSetup randomPassTeam() {
  TeamSetup team;
  team.name = kRandomTeam;
  team.policy = "random";
  team.episode_log = "none";
  return team;
}

TeamSetup prepareEvaluatedTeam(const EvaluationConfig& config) {
  TeamSetup team = randomPassTeam();
  team.name = kEvaluatedTeam;
  if (!config.weights) return team;
  if (!fs::is_directory(*config.weights))
    throw std::runtime_error("weights folder " + config.weights->string() + " does not exist");
  // Greedy players refuse to start without their file; say so once instead of 22 times per game.
  bool has_weights = false;
  for (const auto& entry : fs::directory_iterator(*config.weights))
    has_weights = has_weights || entry.path().extension() == ".weights";
  if (!has_weights) throw std::runtime_error("weights folder " + config.weights->string() + " holds no .weights file");
  const fs::path copy = config.out / "weights";
  replaceWithCopy(*config.weights, copy);
  team.policy = "greedy";
  team.weights = copy;
  if (config.temperature) {
    // The player takes the greedy temperature from its learning conf only: extend the project's one.
    std::ostringstream conf;
    conf << readTextFile(config.game.working_dir / "conf" / "learning.conf") << "\n# set by experiment evaluate\n"
         << "greedy_temperature = " << *config.temperature << "\n";
    const fs::path conf_file = config.out / "learning.conf";
    writeFileAtomically(conf_file, conf.str());
    team.extra_args = {"--learning-conf", conf_file.string()};
  }
  return team;
}

std::string evaluationSettingsText(const EvaluationConfig& config) {
  std::ostringstream settings;
  settings << "weights " << (config.weights ? config.weights->string() : std::string("none")) << "\nseed "
           << config.seed << "\ntemperature " << config.temperature.value_or(0.0) << "\nhalf_time "
           << config.game.half_time.value_or(0.0) << "\n" << profileSettingsLine(config.game) << eraSettingsLineOf(config.game);
  return settings.str();
}

std::vector<GameRecord> runEvaluation(const EvaluationConfig& config, PortAllocator& ports, std::ostream& log) {
  fs::create_directories(config.out);
  checkSettingsFile(config.out / "eval_settings.txt", evaluationSettingsText(config));
  ResultsWriter writer(evaluationResults(config.out), evaluationCsvHeader());
  if (writer.existing().dropped_partial_row)
    log << "evaluate: ignoring a torn last row of " << evaluationResults(config.out) << "\n";
  const TeamSetup subject = prepareEvaluatedTeam(config);
  const TeamSetup opponent = randomPassTeam();

  std::vector<int> pending;
  if (config.only_game && (*config.only_game < 1 || *config.only_game > config.games))
    throw std::runtime_error("evaluation game " + std::to_string(*config.only_game) + " is not one of games 1.." +
                             std::to_string(config.games));
  for (int game = 1; game <= config.games; ++game)
    if (!hasGame(writer.existing(), game) && (!config.only_game || game == *config.only_game)) pending.push_back(game);
  std::vector<GameRecord> records = writer.existing().records;
  Progress progress(config.games, config.games - static_cast<int>(pending.size()), log);

  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::exception_ptr first_error;
  std::vector<int> given_up;
  std::mutex mutex;
  const auto should_stop = [&failed] { return InterruptFlag::raised() || failed.load(); };
  const auto worker = [&] {
    for (std::size_t i = next++; i < pending.size() && !should_stop(); i = next++) {
      const int game = pending[i];
      const std::uint64_t seed = evaluationSeed(config.seed, game);
      const fs::path dir = gameFolder(config.out, "eval", game);
      // What the evaluated midfielders chose, for the report (policyBehaviour); per game, so that
      // parallel games never share a file and a replayed game starts from an empty log.
      TeamSetup logged_subject = subject;
      logged_subject.decision_log = (dir / "decisions" / "mf_{unum}.csv").string();
      try {
        std::optional<GameOutcome> outcome;
        for (int attempt = 1; !outcome; ++attempt) {
          fs::remove_all(dir);
          try {
            const auto slot = holdSlot(config.slots, should_stop);
            outcome = playGame(seriesGameSpec(config.game, logged_subject, opponent, game, seed, dir), ports, should_stop);
          } catch (const GameInterrupted&) {
            throw;
          } catch (const GameError& e) {
            if (attempt >= config.game.attempts) throw;
            progress.note("evaluate: game " + std::to_string(game) + " failed (" + e.what() + "); playing it again");
          }
        }
        tidyGameFolder(config.game, dir);
        const GameRecord record = seriesRecord(game, *outcome, seed);
        writer.append(record);
        progress.gameFinished(record);
        const std::lock_guard lock(mutex);
        records.push_back(record);
      } catch (const GameInterrupted&) {
        failed = true;
      } catch (const GameError& e) {
        // The games are independent: one that keeps failing must not cost the others.
        progress.note("evaluate: game " + std::to_string(game) + " given up (" + e.what() + ")");
        const std::lock_guard lock(mutex);
        given_up.push_back(game);
      } catch (...) {
        const std::lock_guard lock(mutex);
        if (!first_error) first_error = std::current_exception();
        failed = true;
      }
    }
  };
  const int jobs = std::max(1, std::min<int>(config.jobs, static_cast<int>(pending.size())));
  if (jobs == 1) {
    worker();
  } else {
    std::vector<std::jthread> workers;
    for (int j = 0; j < jobs; ++j) workers.emplace_back(worker);
  }
  if (first_error) std::rethrow_exception(first_error);
  if (InterruptFlag::raised()) throw GameInterrupted("interrupted");
  if (!given_up.empty()) {
    std::sort(given_up.begin(), given_up.end());
    std::string list;
    for (const int game : given_up) list += (list.empty() ? "" : ", ") + std::to_string(game);
    throw GameError("evaluation games " + list + " failed (see their server.log); run the command again to play them");
  }
  std::sort(records.begin(), records.end(), [](const auto& a, const auto& b) { return a.game < b.game; });
  return records;
}

}  // namespace pg::experiment
