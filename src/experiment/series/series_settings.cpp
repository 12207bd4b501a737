#include "experiment/series/series_settings.h"

#include <cstdio>
#include <thread>

#include "experiment/run/child_process.h"
#include "experiment/series/profile_file.h"
#include "experiment/series/replay_page.h"
#include "experiment/series/server_era.h"
#include "experiment/util/files.h"

namespace pg::experiment {
namespace fs = std::filesystem;

std::uint64_t learningSeed(std::uint64_t base, int game) { return base + static_cast<std::uint64_t>(game); }
std::uint64_t evaluationSeed(std::uint64_t base, int game) {
  return base + 100000 + static_cast<std::uint64_t>(game);
}

std::string profileSettingsLine(const GameSettings& settings) {
  return "profile " + (settings.profile.empty() ? std::string("default") : profileFingerprint(settings.profile)) + "\n";
}

std::string eraSettingsLineOf(const GameSettings& settings) {
  return settings.era.empty() ? std::string() : eraSettingsLine(settings.era);
}

void setServerArguments(GameSpec& spec, const GameSettings& settings) {
  // One read of the era file gives both its parameters and its options of our server.
  EraArguments era = settings.era.empty() ? EraArguments{} : eraArguments(settings.era);
  spec.extra_server_args = std::move(era.parameters);
  spec.extra_server_args.insert(spec.extra_server_args.end(), settings.server_args.begin(), settings.server_args.end());
  spec.own_server_options = std::move(era.own_server_options);
}

std::vector<std::string> serverArgumentsOf(const GameSettings& settings) {
  GameSpec spec;
  setServerArguments(spec, settings);
  return spec.extra_server_args;
}

std::vector<std::string> ownServerOptionsOf(const GameSettings& settings) {
  GameSpec spec;
  setServerArguments(spec, settings);
  return spec.own_server_options;
}

GameSpec seriesGameSpec(const GameSettings& settings, const TeamSetup& subject, const TeamSetup& opponent,
                        int game, std::uint64_t seed, const fs::path& game_dir) {
  GameSpec spec;
  spec.server = settings.server;
  spec.player = settings.player;
  spec.working_dir = settings.working_dir;
  const bool subject_left = subjectSide(game) == Side::Left;
  spec.left = subject_left ? subject : opponent;
  spec.right = subject_left ? opponent : subject;
  for (TeamSetup* team : {&spec.left, &spec.right}) {
    if (!settings.profile.empty()) team->extra_args.insert(team->extra_args.end(), {"--profile", settings.profile.string()});
    team->extra_args.insert(team->extra_args.end(), settings.player_args.begin(), settings.player_args.end());
    team->extra_args.insert(team->extra_args.end(), {"--log-dir", game_dir.string()});
  }
  spec.seed = seed;
  spec.half_time = settings.half_time;
  spec.out_dir = game_dir;
  spec.timeout = settings.timeout;
  setServerArguments(spec, settings);
  spec.pacing = settings.pacing;
  // The server gzips the .rcg as it writes it: no pass over 20 MB after the game (tidyGameFolder
  // still gzips a plain .rcg, e.g. from a server without zlib). Level 1: see kSeriesLogCompression.
  spec.game_log_compression = settings.gzip_game_logs ? kSeriesLogCompression : 0;
  spec.text_log = settings.keep_text_logs;  // an .rcl that is deleted after the game is not written
  return spec;
}

GameRecord seriesRecord(int game, const GameOutcome& outcome, std::uint64_t seed) {
  GameRecord r;
  r.game = game;
  r.subject_side = subjectSide(game);
  r.left_team = outcome.score.left_team;
  r.right_team = outcome.score.right_team;
  r.left_score = outcome.score.left_score;
  r.right_score = outcome.score.right_score;
  r.cycles = outcome.score.cycle;
  r.wall_seconds = outcome.wall_seconds;
  r.seed = seed;
  return r;
}

void tidyGameFolder(const GameSettings& settings, const fs::path& game_dir) {
  std::error_code error;
  std::vector<fs::path> game_logs;
  for (const auto& entry : fs::directory_iterator(game_dir, error)) {
    if (entry.path().extension() == ".rcl" && !settings.keep_text_logs) fs::remove(entry.path(), error);
    if (entry.path().extension() == ".rcg") game_logs.push_back(entry.path());
  }
  const fs::path gzip = settings.gzip_game_logs ? findInPath("gzip") : fs::path();
  for (const auto& log : gzip.empty() ? std::vector<fs::path>{} : game_logs) {
    try {
      ChildProcess compressor(LaunchSpec{gzip, {"-f", log.string()}, game_dir / "gzip.log", {}, {}});
      while (compressor.running()) std::this_thread::sleep_for(std::chrono::milliseconds(20));
    } catch (const std::exception&) {
      // An uncompressed log is still a log: nothing is lost.
    }
  }
  if (fs::exists(game_dir / "gzip.log") && fs::file_size(game_dir / "gzip.log", error) == 0)
    fs::remove(game_dir / "gzip.log", error);
  if (settings.write_replay_page) writeReplayPage(settings, game_dir);
}

fs::path gameFolder(const fs::path& out, const std::string& prefix, int game) {
  char name[64];
  std::snprintf(name, sizeof name, "%s_%03d", prefix.c_str(), game);
  return out / "games" / name;
}

}  // namespace pg::experiment
