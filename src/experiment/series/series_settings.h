#pragma once
// What every game of a series shares, and the layout of a run folder.
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "experiment/results/game_record.h"
#include "experiment/run/game_runner.h"

namespace pg::experiment {

struct GameSettings {
  std::filesystem::path server;
  std::filesystem::path player;
  std::filesystem::path working_dir;  // the project root (conf/ is read from there)
  std::optional<double> half_time;
  std::chrono::seconds timeout{0};
  // The server era (series/server_era.h): its conf file, empty for the server's own defaults. Like the
  // profile it is read for every game (its parameters come before server_args); the runner checks it
  // before the first game.
  std::filesystem::path era;
  std::vector<std::string> server_args;
  std::vector<std::string> player_args;
  // The base-team profile file of both teams (--profile for every player); empty: the player's default.
  std::filesystem::path profile;
  bool keep_text_logs = false;  // keep the .rcl of series games (the .rcg is always kept)
  bool gzip_game_logs = true;   // gzip the .rcg of series games (a full game is about 20 MB, 2 MB gzipped)
  int attempts = 2;             // a game that fails (timeout, crash) is played again once
  bool write_replay_page = false;  // --html: game.html beside each game's log (series/replay_page.h)
  StartPacing pacing;
};

// zlib level of the series' game logs, written by the server as it goes. Measured on a full game's
// 21.6 MB .rcg (2026-12-17): level 1 makes 5.8 MB in 0.17 s of CPU, level 6 (gzip's default) 4.4 MB
// in 0.73 s; the CPU is spent by the server during the game, so the cheapest level wins.
inline constexpr int kSeriesLogCompression = 1;

// Team names of the series (1-15 characters, as the player requires).
inline constexpr const char* kLearningTeam = "PGLearn";
inline constexpr const char* kEvaluatedTeam = "PGEval";
inline constexpr const char* kRandomTeam = "PGRandom";

// The subject team plays on the left in odd games and on the right in even ones.
inline Side subjectSide(int game) { return game % 2 == 1 ? Side::Left : Side::Right; }

// Seeds of the series: learning game k gets base + k, evaluation game k gets base + 100000 + k (the
// same for every checkpoint, so the checkpoints meet the same random draws).
std::uint64_t learningSeed(std::uint64_t base, int game);
std::uint64_t evaluationSeed(std::uint64_t base, int game);

// The settings-file line that pins the profile of a series ("profile PATH fnv1a64:HEX").
std::string profileSettingsLine(const GameSettings& settings);
// The era's settings line, or nothing for the server's defaults (so that runs made before the option
// existed, all of them on the server's defaults, still match).
std::string eraSettingsLineOf(const GameSettings& settings);
// What a game's server gets on top of the runner's own: spec.extra_server_args = the era's parameters
// followed by server_args, spec.own_server_options = the era's options of our own server (e.g.
// --catch-rules 13, EraArguments::own_server_options). Reads the era file once.
void setServerArguments(GameSpec& spec, const GameSettings& settings);
// The two halves of setServerArguments on their own.
std::vector<std::string> serverArgumentsOf(const GameSettings& settings);
std::vector<std::string> ownServerOptionsOf(const GameSettings& settings);

// A spec for one game of a series with the subject team on `subjectSide(game)`.
GameSpec seriesGameSpec(const GameSettings& settings, const TeamSetup& subject, const TeamSetup& opponent,
                        int game, std::uint64_t seed, const std::filesystem::path& game_dir);

// The record of a finished game of a series.
GameRecord seriesRecord(int game, const GameOutcome& outcome, std::uint64_t seed);

// Removes what a series does not keep (.rcl unless asked to keep it) and gzips the .rcg (when gzip is
// installed and the settings ask for it; the monitor and log players read .rcg.gz); then, when asked,
// writes the game's replay page.
void tidyGameFolder(const GameSettings& settings, const std::filesystem::path& game_dir);

// "games/learn_007"
std::filesystem::path gameFolder(const std::filesystem::path& out, const std::string& prefix, int game);

}  // namespace pg::experiment
