#include "experiment/run/game_runner.h"

#include <sstream>

#include "experiment/run/child_process.h"
#include "experiment/run/connection_watch.h"
#include "experiment/util/files.h"

namespace pg::experiment {
namespace {

using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;

constexpr int kPlayersPerTeam = 11;
constexpr milliseconds kServerStartLimit{10000};
// How often the waits for the end look at the stop flag and the clock; an exit wakes them at once.
constexpr milliseconds kStopCheckInterval{100};
// The server binds its ports a few milliseconds after it starts; look this often until it has.
constexpr milliseconds kPortCheckInterval{1};
// Players save their weights when the game ends; give them time to do so before stopping them.
constexpr milliseconds kPlayerExitGrace{15000};
// A server left alone with no player (all crashed) cannot finish a game in synch mode.
constexpr milliseconds kNoPlayersLimit{20000};

std::string number(double value) {
  std::ostringstream out;
  out.precision(10);
  out << value;
  return out.str();
}

std::string boolText(bool value) { return value ? "true" : "false"; }

// One seed per team: each player draws from seed + 7919 * its uniform number (PlayerAgent), so its
// stream follows the number the server gave it, not the order in which the processes were started.
// (A seed per process made a game depend on the connection order: on a loaded machine two players
// connected the other way round now and then, swapped their streams and played another game.)
std::uint64_t teamSeed(std::uint64_t game_seed, bool right_team) {
  return (game_seed * 100 + (right_team ? 50 : 0) + 1) % 2147483647u;
}

class Game {
 public:
  Game(const GameSpec& spec, const PortLease& ports, const std::function<bool()>& should_stop)
      : spec_(spec), ports_(ports), should_stop_(should_stop) {}

  GameOutcome play() {
    const auto started = Clock::now();
    deadline_ = started + effectiveTimeout(spec_);
    startServer();
    startTeam(spec_.left, false, spec_.out_dir / "left_players.log");
    startTeam(spec_.right, true, spec_.out_dir / "right_players.log");
    waitForServer();
    GameOutcome outcome;
    outcome.players_killed = stopPlayers();
    // Stopped while the players were saving: their weights may be incomplete, so the game does not count.
    if (should_stop_ && should_stop_()) throw GameInterrupted("interrupted");
    outcome.wall_seconds = std::chrono::duration<double>(Clock::now() - started).count();
    readScore(outcome);
    // A server stopped by a signal still ends its game with a final score: our server on SIGTERM, and
    // Slurm's scancel signals every process of a job, the server maybe before the runner. A game
    // short of its length is not the experiment's game.
    if (const auto cycles = expectedCycles(spec_); cycles && outcome.score.cycle < *cycles)
      throw GameError("the game ended at cycle " + std::to_string(outcome.score.cycle) + " of " +
                      std::to_string(*cycles) + " (was the server stopped?); a game cut short does not count");
    return outcome;
  }

  ~Game() {
    stopAll(players_, milliseconds(1000));
    if (server_) server_->stop(milliseconds(1000));
  }

 private:
  void checkStop() {
    if (should_stop_ && should_stop_()) throw GameInterrupted("interrupted");
    if (Clock::now() > deadline_)
      throw GameError("timeout: the game did not end within " + std::to_string(effectiveTimeout(spec_).count()) + " s");
  }

  void startServer() {
    LaunchSpec launch{spec_.server, serverArguments(spec_, ports_), spec_.out_dir / "server.log", {}, spec_.working_dir};
    // A real rcssserver creates its configuration files in RCSS_CONF_DIR: keep them out of $HOME.
    if (!isOwnServer(spec_.server)) {
      const auto conf = spec_.out_dir / "rcssserver-conf";
      std::filesystem::create_directories(conf);
      launch.env.emplace_back("RCSS_CONF_DIR", conf.string());
    }
    server_.emplace(launch);
    const auto limit = Clock::now() + kServerStartLimit;
    while (udpPortFree(ports_.playerPort())) {
      if (!server_->running())
        throw GameError("the server exited at start-up (code " + std::to_string(server_->exitCode().value_or(-1)) +
                        "), see " + (spec_.out_dir / "server.log").string());
      if (Clock::now() > limit) throw GameError("the server did not open its port within 10 s");
      checkStop();
      waitForAnyExit({&*server_}, kPortCheckInterval);
    }
  }

  // One player after another, each once the one before has its number: the order of the numbers is
  // the order of the start, without pauses longer than a player needs to connect.
  // A player that never connected is given up on (the others are not held up), but then the game
  // fails: a game short of a player is not the experiment's game, and the series plays it again.
  void startTeam(const TeamSetup& team, bool right_team, const std::filesystem::path& log) {
    ConnectionWatch watch(log);
    for (int index = 0; index < kPlayersPerTeam; ++index) {
      // Counted afresh for each player: one that never connected does not hold up the others.
      const int target = watch.connected() + 1;
      const auto args = playerArguments(team, ports_.playerPort(), index, teamSeed(spec_.seed, right_team));
      LaunchSpec launch{spec_.player, args, log, {}, spec_.working_dir};
      launch.batch_scheduling = spec_.batch_scheduled_players;
      players_.emplace_back(launch);
      const auto limit = Clock::now() + spec_.pacing.connect_limit;
      while (!watch.waitFor(target, players_.back(), milliseconds(200))) {
        checkStop();
        if (!players_.back().running() || Clock::now() >= limit) break;  // the game goes on without it
      }
      checkStop();
    }
    if (const int connected = watch.connected(); connected < kPlayersPerTeam)
      throw GameError("only " + std::to_string(connected) + " of " + std::to_string(kPlayersPerTeam) + " " +
                      team.name + " players connected (see " + log.string() +
                      "); a game short of players does not count");
  }

  bool anyPlayerRunning() {
    bool any = false;
    for (auto& p : players_) any = p.running() || any;
    return any;
  }

  void waitForServer() {
    std::optional<Clock::time_point> players_gone_since;
    while (server_->running()) {
      checkStop();
      if (!anyPlayerRunning()) {
        if (!players_gone_since) players_gone_since = Clock::now();
        if (Clock::now() - *players_gone_since > kNoPlayersLimit)
          throw GameError("every player exited but the server kept running");
      }
      waitForAnyExit({&*server_}, kStopCheckInterval);
    }
  }

  int stopPlayers() {
    const auto limit = Clock::now() + kPlayerExitGrace;
    std::vector<ChildProcess*> players;
    for (auto& p : players_) players.push_back(&p);
    while (anyPlayerRunning() && Clock::now() < limit) {
      if (should_stop_ && should_stop_()) break;
      waitForAnyExit(players, std::min(kStopCheckInterval, std::chrono::duration_cast<milliseconds>(limit - Clock::now())));
    }
    int killed = 0;
    std::string failed;  // players that ended by themselves with an error
    for (std::size_t i = 0; i < players_.size(); ++i) {
      if (players_[i].running()) ++killed;
      else if (const int code = players_[i].exitCode().value_or(0); code != 0)
        failed += " " + playerName(i) + " (code " + std::to_string(code) + ")";
    }
    stopAll(players_, milliseconds(2000));
    // A player that lost its server (exit 3) or failed otherwise did not play the game to its end: a
    // server that stalled and came back finishes its game with nobody on the field, which must not count.
    if (!failed.empty())
      throw GameError("players exited with an error:" + failed + " (exit 3: the server stopped answering)");
    return killed;
  }

  std::string playerName(std::size_t index) const {
    const bool right = index >= static_cast<std::size_t>(kPlayersPerTeam);
    return (right ? spec_.right.name : spec_.left.name) + " " + std::to_string(index % kPlayersPerTeam + 1);
  }

  void readScore(GameOutcome& outcome) {
    outcome.rcg = findGameLog(spec_.out_dir);
    const std::string server_output = readTextFile(spec_.out_dir / "server.log");
    if (outcome.rcg) {
      // Our server prints the end of its game log; a full game's log is 20 MB to decompress otherwise.
      if (auto score = findFinalLine(server_output)) {
        outcome.score = *score;
        outcome.score_source = "rcg (the server's FINAL line)";
        return;
      }
      if (auto score = readFinalScoreFromRcg(*outcome.rcg)) {
        outcome.score = *score;
        outcome.score_source = "rcg";
        return;
      }
    }
    if (auto score = findResultLine(server_output)) {
      outcome.score = *score;
      outcome.score_source = "RESULT line";
      return;
    }
    throw GameError("no final score: no .rcg with a (team ...) record and no RESULT line in " +
                    (spec_.out_dir / "server.log").string());
  }

  const GameSpec& spec_;
  const PortLease& ports_;
  const std::function<bool()>& should_stop_;
  Clock::time_point deadline_{};
  std::optional<ChildProcess> server_;
  std::vector<ChildProcess> players_;
};

}  // namespace

bool isOwnServer(const std::filesystem::path& server) { return server.filename() == "soccer_server"; }

std::vector<std::string> serverArguments(const GameSpec& spec, const PortLease& ports) {
  const std::string dir = spec.out_dir.string();
  std::vector<std::string> args = {
      "server::port=" + std::to_string(ports.playerPort()),
      "server::coach_port=" + std::to_string(ports.coachPort()),
      "server::olcoach_port=" + std::to_string(ports.onlineCoachPort()),
      "server::synch_mode=" + boolText(true),
      "server::auto_mode=" + boolText(true),
      "server::nr_extra_halfs=0",
      "server::penalty_shoot_outs=" + boolText(false),
      "server::game_logging=" + boolText(true),
      "server::game_log_dir=" + dir,
      "server::text_log_dir=" + dir,
      "player::random_seed=" + std::to_string(spec.seed),
  };
  if (!spec.text_log) args.push_back("server::text_logging=" + boolText(false));
  if (spec.game_log_compression > 0)
    args.push_back("server::game_log_compression=" + std::to_string(spec.game_log_compression));
  if (spec.half_time) args.push_back("server::half_time=" + number(*spec.half_time));
  if (isOwnServer(spec.server)) {
    args.push_back("--seed");
    args.push_back(std::to_string(spec.seed));
    args.insert(args.end(), spec.own_server_options.begin(), spec.own_server_options.end());
  }
  args.insert(args.end(), spec.extra_server_args.begin(), spec.extra_server_args.end());
  return args;
}

std::vector<std::string> playerArguments(const TeamSetup& team, int port, int index, std::uint64_t seed) {
  std::vector<std::string> args = {"--host", "127.0.0.1", "--port", std::to_string(port), "--team", team.name};
  if (index == 0) args.push_back("--goalie");
  args.insert(args.end(), {"--seed", std::to_string(seed)});
  if (!team.policy.empty()) args.insert(args.end(), {"--policy", team.policy});
  if (team.weights) args.insert(args.end(), {"--weights", team.weights->string()});
  if (team.temperature) args.insert(args.end(), {"--temperature", number(*team.temperature)});
  if (team.learning_rate) args.insert(args.end(), {"--learning-rate", number(*team.learning_rate)});
  if (team.episode_log) args.insert(args.end(), {"--episode-log", *team.episode_log});
  if (team.decision_log) args.insert(args.end(), {"--decision-log", *team.decision_log});
  args.insert(args.end(), team.extra_args.begin(), team.extra_args.end());
  return args;
}

std::optional<int> expectedCycles(const GameSpec& spec) {
  // Server options that change the game's length make it unknown here.
  for (const auto& arg : spec.extra_server_args)
    if (arg.find("half_time") != std::string::npos || arg.find("nr_normal_halfs") != std::string::npos ||
        arg.find("simulator_step") != std::string::npos)
      return std::nullopt;
  // Two halves of half_time seconds at 10 cycles a second (no extra time, no penalties: serverArguments).
  return static_cast<int>(2.0 * spec.half_time.value_or(300.0) * 10.0 + 0.5);
}

std::chrono::seconds effectiveTimeout(const GameSpec& spec) {
  if (spec.timeout.count() > 0) return spec.timeout;
  // Two halves of half_time seconds, 10 cycles a second; allow 0.2 s of wall time per cycle.
  const double cycles = 2.0 * spec.half_time.value_or(300.0) * 10.0;
  return std::chrono::seconds(120 + static_cast<long>(cycles * 0.2));
}

GameOutcome playGame(const GameSpec& spec, PortAllocator& ports, const std::function<bool()>& should_stop) {
  std::filesystem::create_directories(spec.out_dir);
  const PortLease lease = ports.acquire();
  Game game(spec, lease, should_stop);
  return game.play();
}

}  // namespace pg::experiment
