#pragma once
// Plays one game: a server, the left team, the right team, waits for the end and reads the score.
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "experiment/logs/final_score.h"
#include "experiment/run/port_allocator.h"

namespace pg::experiment {

struct TeamSetup {
  std::string name;
  std::string policy;  // learn | greedy | random; empty: the player's default
  std::optional<std::filesystem::path> weights;
  std::optional<double> temperature;
  std::optional<double> learning_rate;
  // Passed to every player as --episode-log; the player names its own file from it.
  std::optional<std::string> episode_log;
  std::vector<std::string> extra_args;  // appended to every player's command line
  // Passed as --decision-log (one CSV row per midfielder decision); none when unset.
  std::optional<std::string> decision_log;
};

// The server hands out uniform numbers in connection order, and the first team to connect plays on
// the left: the goalie must be in before its team mates, the left team before the right one. So each
// player is started once the one before it has its number (it printed "connected as"); a player that
// has not connected within `connect_limit` is given up on and the next one started; the game then
// fails (GameError) once its team is started, since a game short of players must not count.
struct StartPacing {
  std::chrono::milliseconds connect_limit{10000};
};

struct GameSpec {
  std::filesystem::path server;  // build/bin/soccer_server or a real rcssserver
  std::filesystem::path player;  // build/bin/player
  std::filesystem::path working_dir;  // the children's folder: the project root, where conf/ lies
  TeamSetup left;
  TeamSetup right;
  std::uint64_t seed = 1;
  std::optional<double> half_time;     // seconds (server::half_time)
  std::filesystem::path out_dir;       // logs of this game: .rcg, .rcl, server.log, players
  std::chrono::seconds timeout{0};     // 0: derived from half_time
  std::vector<std::string> extra_server_args;
  // Options only soccer_server takes (an era's rule that is no parameter, e.g. --catch-rules 13): given
  // to our server before extra_server_args, and not to a real rcssserver.
  std::vector<std::string> own_server_options;
  StartPacing pacing;
  // server::game_log_compression: the server writes the .rcg gzipped as it goes (FILE.rcg.gz); 0 = a
  // plain .rcg.
  int game_log_compression = 0;
  // server::text_logging: the .rcl of every command (series games delete it unless asked to keep it).
  bool text_log = true;
  // The players as SCHED_BATCH. In synch mode the server sends each player its sensors and its
  // (think) in one burst per cycle; a player woken by the first datagram used to preempt the server
  // there, in the middle of the burst (33 000 involuntary context switches of the server in a game,
  // 1 600 with batch players; the players' own voluntary switches fell from 179 000 to 155 000).
  // Measured (2026-12-18, 10 evaluation games, --jobs 2, the same server and player, two rounds
  // each): 66.3 and 66.5 s with batch players, 71.3 and 71.9 s without. Keeping each of two games on
  // its own core as well was tried and gave 71.0 and 71.5 s: the kernel balances the two games' load
  // better than a fixed split. A synch-mode game plays the same whatever the scheduling.
  bool batch_scheduled_players = true;
};

struct GameOutcome {
  FinalScore score;
  double wall_seconds = 0.0;
  std::optional<std::filesystem::path> rcg;
  std::string score_source;  // "rcg" or "RESULT line"
  int players_killed = 0;    // players that had not exited by themselves after the server ended
};

class GameError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class GameInterrupted : public GameError {
 public:
  using GameError::GameError;
};

// True for our own server, which takes --seed; a real rcssserver gets the server:: options only.
bool isOwnServer(const std::filesystem::path& server);

// The server's command line (without the program) for a game on the given ports.
std::vector<std::string> serverArguments(const GameSpec& spec, const PortLease& ports);
// One player's command line (without the program). index 0 is the goalie.
std::vector<std::string> playerArguments(const TeamSetup& team, int port, int index, std::uint64_t seed);

std::chrono::seconds effectiveTimeout(const GameSpec& spec);
// The cycle a full game ends at (two halves of half_time); none when server options change the length.
std::optional<int> expectedCycles(const GameSpec& spec);

// Plays the game; throws GameError (no score, timeout, a child that cannot start) or GameInterrupted
// (should_stop() became true). Every child is stopped before it returns or throws.
GameOutcome playGame(const GameSpec& spec, PortAllocator& ports, const std::function<bool()>& should_stop);

}  // namespace pg::experiment
