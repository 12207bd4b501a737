#pragma once
// Test-side machinery of the live tests: child processes (soccer_server, scenario_player, player),
// a trainer client that drives the cycles and collects the truth (see_global, global frame), the
// scenario player's CSV, and small statistics.
#include <sys/types.h>

#include <chrono>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "common/geom/side.h"
#include "common/geom/vector2.h"
#include "common/params/player_type.h"
#include "common/params/server_param.h"
#include "server/net/udp_client.h"

namespace pg::live {

// A fresh directory under /tmp, removed at the end unless PASSGRAD_KEEP_LIVE is set.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

// Environment variables a child gets on top of ours (name, value).
using Environment = std::vector<std::pair<std::string, std::string>>;

// A child process; stdout goes to a pipe (readable line by line) or a file, stderr to a file.
class ChildProcess {
 public:
  ChildProcess(const std::vector<std::string>& argv, const std::filesystem::path& stderr_file,
               const std::optional<std::filesystem::path>& stdout_file = std::nullopt,
               const std::optional<std::filesystem::path>& working_dir = std::nullopt,
               const Environment& environment = {});
  ~ChildProcess();  // SIGTERM, then SIGKILL after a grace period
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  // The next stdout line (pipe mode only), nullopt after `timeout` or at end of file.
  std::optional<std::string> readLine(std::chrono::milliseconds timeout);
  // Sends SIGTERM and waits up to `grace` for the exit; then SIGKILL. Returns the exit status.
  int stop(std::chrono::milliseconds grace = std::chrono::milliseconds(3000));
  bool running();

 private:
  pid_t pid_ = -1;
  int out_fd_ = -1;
  std::string pending_;
  int status_ = -1;
};

std::string binary(const std::string& name);  // PASSGRAD_BIN_DIR/name

// The server binary the live tests run against: PASSGRAD_LIVE_SERVER if set (e.g. a real rcssserver),
// else nullopt (the project's soccer_server).
std::optional<std::string> externalServer();

// The server under test, logging into `dir`, noise on (the defaults), trainer allowed with the
// referee kept. Ours runs on ephemeral ports it reports on stdout. An external rcssserver
// (PASSGRAD_LIVE_SERVER) binds every interface on fixed ports: it gets the first free triple found
// from 16000 up (run the tests inside `unshare -n`), player::random_seed instead of --seed, and
// RCSS_CONF_DIR inside `dir` so that it never writes ~/.rcssserver.
class ServerProcess {
 public:
  ServerProcess(const std::filesystem::path& dir, bool synch, std::vector<std::string> extra = {});
  bool external() const { return external_; }
  int playerPort() const { return player_port_; }
  int trainerPort() const { return trainer_port_; }
  // Ends the server (SIGTERM: it closes and renames its logs); returns the exit status.
  int stop() { return process_->stop(); }
  // The finished .rcl/.rcg in the log dir (after stop()).
  std::optional<std::filesystem::path> logFile(const std::string& extension) const;

 private:
  void startOurs(bool synch, const std::vector<std::string>& extra);
  void startExternal(const std::string& path, bool synch, const std::vector<std::string>& extra);

  std::filesystem::path dir_;
  bool external_ = false;
  std::unique_ptr<ChildProcess> process_;
  int player_port_ = 0;
  int trainer_port_ = 0;
};

// ---- truth ----

struct TruthPlayer {
  std::string team;
  int unum = 0;
  bool goalie = false;
  int type = 0;
  Vec2 pos = Vec2::Zero();
  Vec2 vel = Vec2::Zero();
  double body = 0.0;  // global, degrees
};

struct TruthFrame {
  int time = 0;
  Vec2 ball_pos = Vec2::Zero();
  Vec2 ball_vel = Vec2::Zero();
  std::vector<TruthPlayer> players;
  const TruthPlayer* find(const std::string& team, int unum) const;
};

std::optional<TruthFrame> parseSeeGlobal(const std::string& text);

// The trainer: connects with eye and ear on and drives the game. In synch mode it answers every (think) with
// the script's commands and (done) (the server waits for it), in real time it sends the script's
// commands after every see_global.
class Trainer {
 public:
  explicit Trainer(int port);
  // Called once per cycle with the frames so far (the last one is the current cycle); returns the
  // commands to send now (may be empty), one per datagram: the server reads one trainer command per
  // datagram. `stop` set to true ends the run.
  using Script = std::function<std::vector<std::string>(const std::vector<TruthFrame>& frames, bool& stop)>;
  // Runs until the script stops, `max_frames` frames, or `wall_limit` passes. False on timeout
  // (no message for 3 s) or wall limit.
  bool run(const Script& script, int max_frames, std::chrono::milliseconds wall_limit);

  const std::vector<TruthFrame>& frames() const { return frames_; }
  // Referee messages heard, with the time they came (e.g. "goalie_catch_ball_l").
  const std::vector<std::pair<int, std::string>>& referee() const { return referee_; }
  // Parallel to referee(): how many see_global frames had come before each referee message.
  const std::vector<std::size_t>& refereeFrames() const { return referee_frames_; }
  const ServerParam& serverParam() const { return sp_; }
  const PlayerType& playerType(int id) const;

 private:
  void handle(const std::string& datagram, const Script& script, bool& stop);

  server::UdpClient udp_;
  bool connected_ = false;
  ServerParam sp_;
  std::vector<PlayerType> types_;
  std::vector<TruthFrame> frames_;
  std::vector<std::pair<int, std::string>> referee_;
  std::vector<std::size_t> referee_frames_;
};

// ---- the scenario player's estimates ----

struct EstimateRow {
  int cycle = 0;
  std::string mode;
  Vec2 self = Vec2::Zero();
  double body = 0.0;
  bool self_seen = false;
  Vec2 ball = Vec2::Zero();
  bool ball_seen = false;
  double ball_conf = 0.0;
  bool kickable = false;
  int body_counter = 0;   // sum of the body command counters of this cycle's sense_body
  std::string body_cmd;   // "-" when none
};

std::vector<EstimateRow> readEstimates(const std::filesystem::path& csv);

// Converts a global-frame position into the own frame of a player on `side` (mirrors for the right).
Vec2 toOwnFrame(const Vec2& global, Side side);

double median(std::vector<double> values);

// Runs scenario_player with the given arguments against `server`.
std::unique_ptr<ChildProcess> startScenarioPlayer(const ServerProcess& server, const std::filesystem::path& dir,
                                                  const std::string& team, const std::string& scenario,
                                                  const std::filesystem::path& csv,
                                                  const std::vector<std::string>& extra = {});

}  // namespace pg::live
