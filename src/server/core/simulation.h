#pragma once
// The simulation core of our rcssserver-19-compatible server: connections (as slots, no sockets),
// client and trainer command execution, the physics step and the automatic referees. server-io drives
// it: it feeds datagram texts in, calls step() once per cycle and delivers what state() and
// takeEvents() show. See CONTRACT.md next to this file.
#include <cstdint>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include "common/params/player_param.h"
#include "common/params/player_type.h"
#include "common/params/server_param.h"
#include "server/core/world_state.h"

namespace pg::server {

struct ConnectResult {
  std::optional<PlayerId> player;  // set on success
  std::string error;               // exact rcssserver reply, e.g. "(error no_more_team)", on failure
  PlayMode mode = PlayMode::BeforeKickOff;
  bool ok() const { return player.has_value(); }
};

// What one player datagram asked for besides its effect on the world.
struct CommandResult {
  std::vector<std::string> replies;  // texts to send back, in order, without the trailing NUL
  bool done = false;                 // `(done)` seen (synch mode)
  bool bye = false;                  // `(bye)`: the player was disconnected
  bool sense_body_requested = false; // `(sense_body)`: send an extra sense_body now
  std::optional<int> compression;    // `(compression N)`: switch zlib level after the reply
};

struct TrainerResult {
  std::vector<std::string> replies;
  bool done = false;
  std::optional<bool> eye;  // `(eye on|off)` changed the trainer's visual
  std::optional<bool> ear;  // `(ear on|off)`
};

class Referees;  // the rule set, one class per rule (referee/)

// Whose goalkeeper catch: rcssserver 19's (the default) or 13.2.2's, the server of the paper's time.
// 19 bans the next catch for catch_ban_cycle after every catch command in play_on, also one that
// missed the area, and a failed draw punches the ball back. 13.2.2 bans only after a catch whose ball
// was in the area (its own catchable_area_l, no player-type stretch), a failed catch_probability draw
// leaves the ball alone, and its reliable area is its whole area with its defaults.
enum class CatchRules { Rcssserver19, Rcssserver13 };

class Simulation {
 public:
  // `noise=false` switches off every random perturbation (movement, turn, kick, tackle noise and
  // Bernoulli catch/tackle/foul draws resolve to their expected outcome) for deterministic tests;
  // the parameters sent to clients are unchanged.
  Simulation(ServerParam sp, PlayerParam pp, std::uint64_t seed, bool noise = true);
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  // --- connections (spec 1.2, 1.5) ---
  ConnectResult connect(std::string_view team, bool goalie, double version);
  ConnectResult reconnect(std::string_view team, int unum);
  void disconnect(PlayerId id);  // bye / client gone: disabled and moved off the pitch
  // Parses a whole init-port datagram ("(init Alpha (version 19) (goalie))" or "(reconnect Alpha 3)")
  // and connects; errors are the exact rcssserver replies (illegal_teamname, unknown_command, ...).
  ConnectResult handleInitDatagram(std::string_view datagram);
  bool allPlayersConnected() const;  // 22 enabled players (auto-mode kick-off wait)
  int connectedCount() const;

  // --- commands ---
  CommandResult executePlayerCommands(PlayerId id, std::string_view datagram);
  TrainerResult executeTrainerCommand(std::string_view datagram);
  // Online coach `(change_player_type UNUM TYPE)` for the coach of `side`, with the real server's
  // limits (not in play_on, subs_max, pt_max); returns the reply, e.g. "(ok change_player_type 3 5)".
  std::string onlineCoachChangePlayerType(Side side, int unum, int type);

  // --- game flow ---
  void startKickOff();  // trainer (start) / monitor (dispstart) / auto mode
  void step();          // one simulator cycle (spec 4.1)
  bool isGameOver() const { return state_.game.play_mode == PlayMode::TimeOver; }

  const WorldState& state() const { return state_; }
  WorldState& mutableState() { return state_; }  // tests and trainer-like set-up only
  // Everything emitted since the last call (referee texts, says, type changes).
  SimEvents takeEvents();

  const ServerParam& serverParam() const { return sp_; }
  const PlayerParam& playerParam() const { return pp_; }  // random_seed = the seed actually used
  const std::vector<PlayerType>& playerTypes() const { return types_; }
  const PlayerType& typeOf(PlayerId id) const { return types_[state_.player(id).type]; }
  bool noise() const { return noise_; }
  void setCatchRules(CatchRules rules) { catch_rules_ = rules; }
  CatchRules catchRules() const { return catch_rules_; }

  // --- used by the command executors and referees (not part of server-io's contract) ---
  std::mt19937_64& rng() { return rng_; }
  double uniform(double lo, double hi);    // with noise off: the midpoint (0 for symmetric ranges)
  bool bernoulli(double p);                // with noise off: p >= 0.5
  void announce(std::string text);         // referee message
  void changePlayMode(PlayMode mode);      // announces it (except goals) and tells the referees
  void changePlayerType(PlayerId id, int type);
  void recoverAll();                       // stamina, effort, recovery, capacity, hear capacity
  Referees& referees() { return *referees_; }
  // True for the modes in which kick/tackle have no effect (spec 3.4).
  bool isDeadBallMode() const;
  // Ball to `pos` at rest; `kick_off_side` remembers who takes the restart (nullopt = neutral).
  void placeBall(std::optional<Side> kick_off_side, const Vec2& pos);
  void placeBall(PlayMode mode, std::optional<Side> kick_off_side, const Vec2& pos);
  std::optional<Side> kickOffSide() const { return kick_off_side_; }
  void clearBallCatcher() { state_.ball_holder.reset(); }
  void collisions();                       // iterative ball/player and player/player separation
  void placePlayersInField();              // players outside pitch+margin pulled back to its edge
  void score(Side side);                   // counts only for a team that has players
  void callHalfTime(Side kick_off_side, int half_count);
  void dropBall(const Vec2& pos);          // drop_ball then play_on at once
  bool teamEnabled(Side side) const;
  bool ballKickable(const PlayerState& p) const;
  void setLastPlayOnStart(int time) { last_playon_start_ = time; }
  int lastPlayOnStart() const { return last_playon_start_; }  // the cycle play_on last began

 private:
  friend class CommandExecutor;
  void placeAtBench(PlayerState& p) const;
  void recoverPlayer(PlayerState& p) const;
  void assignPlayerTypes();
  void kickOff();
  void stepPlayers();   // leg effects, command-flag reset, arm age (4.1 step 1)
  void moveObjects();   // _inc of every enabled object, collisions, held ball
  void updatePlayerCapacities();
  void freshenFlags();  // starts a new cycle's flags once the previous cycle's were read

  ServerParam sp_;
  PlayerParam pp_;
  std::vector<PlayerType> types_;
  bool noise_;
  CatchRules catch_rules_ = CatchRules::Rcssserver19;
  std::mt19937_64 rng_;
  WorldState state_;
  SimEvents events_;
  std::unique_ptr<Referees> referees_;
  std::array<bool, 2> team_claimed_{false, false};
  std::optional<Side> kick_off_side_;
  int last_playon_start_ = 0;
  bool trainer_ear_ = false;
  bool trainer_eye_ = false;
  bool flags_stale_ = false;
  std::array<int, 2> subs_count_{0, 0};                 // online-coach substitutions after the first kick-off
  std::array<std::vector<int>, 2> type_used_count_;      // per type: assignments since the first kick-off
};

}  // namespace pg::server
