#include "experiment/series/learning_series.h"

#include <algorithm>
#include <charconv>
#include <sstream>

#include "experiment/run/interrupt.h"
#include "experiment/series/progress.h"
#include "experiment/util/files.h"

namespace pg::experiment {
namespace fs = std::filesystem;
namespace {

constexpr const char* kMarker = "game";          // the game the snapshot was taken before
constexpr const char* kSizes = "episode_sizes";  // "<file name> <bytes>" per episode log

std::string episodeSizes(const LearningLayout& layout) {
  std::ostringstream out;
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(layout.episodes(), error))
    if (entry.is_regular_file()) out << entry.path().filename().string() << ' ' << entry.file_size() << '\n';
  return out.str();
}

void truncateEpisodes(const LearningLayout& layout, const std::string& sizes) {
  std::istringstream in(sizes);
  std::string name;
  std::uintmax_t bytes = 0;
  std::vector<std::string> known;
  while (in >> name >> bytes) {
    known.push_back(name);
    const fs::path file = layout.episodes() / name;
    if (fs::exists(file) && fs::file_size(file) > bytes) fs::resize_file(file, bytes);
  }
  // A log that the replayed game created from nothing goes too.
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(layout.episodes(), error))
    if (std::find(known.begin(), known.end(), entry.path().filename().string()) == known.end())
      fs::remove(entry.path(), error);
}

std::vector<GameRecord> sortedRecords(std::vector<GameRecord> records) {
  std::sort(records.begin(), records.end(), [](const auto& a, const auto& b) { return a.game < b.game; });
  return records;
}

}  // namespace

std::string learningCsvHeader() { return csvHeader("learning_side"); }

void takeSnapshot(const LearningLayout& layout, int game) {
  const fs::path snapshot = layout.snapshot();
  const fs::path building = snapshot.string() + ".new";
  fs::remove_all(building);
  fs::create_directories(building);
  replaceWithCopy(layout.weights(), building / "weights");
  writeFileAtomically(building / kSizes, episodeSizes(layout));
  writeFileAtomically(building / kMarker, std::to_string(game) + "\n");
  fs::remove_all(snapshot);
  fs::rename(building, snapshot);
}

bool restoreSnapshot(const LearningLayout& layout, int game) {
  const fs::path snapshot = layout.snapshot();
  const std::string marker = readTextFile(snapshot / kMarker);
  int taken_before = 0;
  const auto [end, error] = std::from_chars(marker.data(), marker.data() + marker.size(), taken_before);
  if (error != std::errc() || taken_before != game) return false;
  replaceWithCopy(snapshot / "weights", layout.weights());
  truncateEpisodes(layout, readTextFile(snapshot / kSizes));
  return true;
}

std::vector<GameRecord> runLearning(const LearningConfig& config, PortAllocator& ports, std::ostream& log) {
  const LearningLayout layout(config.out);
  fs::create_directories(layout.weights());
  fs::create_directories(layout.episodes());
  std::ostringstream settings;
  settings << "seed " << config.seed << "\ntemperature " << config.temperature << "\nlearning_rate "
           << config.learning_rate << "\nhalf_time " << config.game.half_time.value_or(0.0) << "\n"
           << profileSettingsLine(config.game) << eraSettingsLineOf(config.game);
  if (!config.reward_baseline.empty()) settings << "reward_baseline " << config.reward_baseline << "\n";
  // Only a reward other than the player's default is written, so that the settings files of runs made
  // before the option existed still match.
  if (!config.reward.empty()) settings << "reward " << config.reward << "\n";
  checkSettingsFile(config.out / "learn_settings.txt", settings.str());
  ResultsWriter writer(layout.results(), learningCsvHeader());
  std::vector<GameRecord> records = writer.existing().records;
  if (writer.existing().dropped_partial_row) log << "learn: ignoring a torn last row of " << layout.results() << "\n";

  TeamSetup learner{kLearningTeam, "learn", layout.weights(), config.temperature, config.learning_rate,
                    (layout.episodes() / "mf_{unum}.csv").string(), {}, std::nullopt};
  if (!config.reward_baseline.empty()) learner.extra_args = {"--reward-baseline", config.reward_baseline};
  if (!config.reward.empty()) learner.extra_args.insert(learner.extra_args.end(), {"--reward", config.reward});
  const TeamSetup random_team{kRandomTeam, "random", std::nullopt, std::nullopt, std::nullopt, std::string("none"), {},
                              std::nullopt};

  // Games run in order: each one starts from the weights the previous one left.
  int next = 1;
  while (hasGame(writer.existing(), next)) ++next;
  Progress progress(config.games, next - 1, log);
  if (next > 1 && next <= config.games) log << "learn: resuming after game " << next - 1 << "\n";
  if (config.on_game_recorded && next > 1) config.on_game_recorded(next - 1);
  for (int game = next; game <= config.games; ++game) {
    if (restoreSnapshot(layout, game))
      log << "learn: game " << game << " was cut short before; weights and episode logs put back\n";
    else
      takeSnapshot(layout, game);
    const std::uint64_t seed = learningSeed(config.seed, game);
    const fs::path dir = gameFolder(config.out, "learn", game);
    // The learners' decisions of this game (how their choices change as they learn).
    TeamSetup logged_learner = learner;
    logged_learner.decision_log = (dir / "decisions" / "mf_{unum}.csv").string();
    std::optional<GameOutcome> outcome;
    for (int attempt = 1; !outcome; ++attempt) {
      fs::remove_all(dir);
      try {
        outcome = playGame(seriesGameSpec(config.game, logged_learner, random_team, game, seed, dir), ports,
                           [] { return InterruptFlag::raised(); });
      } catch (const GameInterrupted&) {
        throw;
      } catch (const GameError& e) {
        if (attempt >= config.game.attempts) throw;
        log << "learn: game " << game << " failed (" << e.what() << "); playing it again\n";
        restoreSnapshot(layout, game);
      }
    }
    tidyGameFolder(config.game, dir);
    // The checkpoint first, the row second: a row in learn.csv promises that its checkpoint exists.
    if (std::find(config.checkpoints.begin(), config.checkpoints.end(), game) != config.checkpoints.end())
      replaceWithCopy(layout.weights(), layout.checkpoint(game));
    const GameRecord record = seriesRecord(game, *outcome, seed);
    writer.append(record);
    records.push_back(record);
    progress.gameFinished(record);
    if (config.on_game_recorded) config.on_game_recorded(game);
  }
  return sortedRecords(records);
}

}  // namespace pg::experiment
