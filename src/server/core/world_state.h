#pragma once
// The complete simulated state of one game, in the GLOBAL frame (spec section "Conventions"): what the
// sensors, the logs and the monitor read. Only the Simulation writes it; everything here is plain data.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "common/geom/side.h"
#include "common/geom/vector2.h"
#include "common/protocol/play_mode.h"

namespace pg::server {

inline constexpr int kTeamSize = 11;
inline constexpr int kMaxPlayers = 2 * kTeamSize;

// A player slot: side plus uniform number 1..11.
struct PlayerId {
  Side side = Side::Left;
  int unum = 0;
  int index() const { return (side == Side::Left ? 0 : kTeamSize) + unum - 1; }
  static PlayerId fromIndex(int i) { return {i < kTeamSize ? Side::Left : Side::Right, i % kTeamSize + 1}; }
  bool operator==(const PlayerId&) const = default;
};

inline int sideIndex(Side s) { return s == Side::Left ? 0 : 1; }

struct BallState {
  Vec2 pos{0.0, 0.0};
  Vec2 vel{0.0, 0.0};
  Vec2 accel{0.0, 0.0};
};

enum class ViewWidth { Narrow, Normal, Wide };

// The pointing arm (spec 3.10). `timer` counts cycles since the last pointto (ages once per step);
// it starts "expired" so a fresh player is movable and not pointing.
struct ArmState {
  Vec2 target{0.0, 0.0};  // global point the arm points at
  int timer = 1 << 20;
  bool movable(int point_to_ban) const { return timer >= point_to_ban; }
  bool pointing(int point_to_duration) const { return timer < point_to_duration; }
  int movableIn(int point_to_ban) const { return movable(point_to_ban) ? 0 : point_to_ban - timer; }
  int expiresIn(int point_to_duration) const { return pointing(point_to_duration) ? point_to_duration - timer : 0; }
};

// One leg's command of the current cycle (the split dash drives the legs separately, spec 3.1).
struct LegCommand {
  enum class Type { None, Dash, Turn, Move, Tackle } type = Type::None;
  double power = 0.0;
  double dir = 0.0;
};

// Per-cycle bookkeeping of the exclusive body command (spec 3): internal to the core, but kept
// here so that the whole game state is one copyable value.
struct CommandSlots {
  bool body_done = false;
  bool turn_neck_done = false;
  int kick_cycles = -1;  // >= 0: kicked (or tried to) in the previous cycle -> fullstate 'k'
  int dash_cycles = -1;  // >= 0: dashed in the previous cycle (foul detection)
  LegCommand left, right;
};

// Which forms of hearing a player wants, per team (spec 3.10 `ear`); index 0 = own team, 1 = opponents.
struct EarState {
  std::array<bool, 2> complete{true, true};
  std::array<bool, 2> partial{false, false};
};

// Cumulative counts of executed commands, as printed in sense_body and the game log.
struct CommandCounters {
  int kick = 0, dash = 0, turn = 0, say = 0, turn_neck = 0, catch_ = 0, move = 0, change_view = 0,
      change_focus = 0, tackle = 0, pointto = 0, attentionto = 0;
};

// What happened to a player during the current cycle (shown in fullstate/the game log state mask,
// cleared after the log is written).
struct CycleFlags {
  bool kick = false, kick_fault = false, catch_ = false, catch_fault = false, tackle = false,
       tackle_fault = false, ball_collision = false, player_collision = false, post_collision = false,
       foul_charged = false, back_pass = false, free_kick_fault = false;
};

enum class Card { None, Yellow, Red };

struct PlayerState {
  bool connected = false;  // slot taken by a client (stays true after bye only while `enabled`)
  bool enabled = false;    // takes part in the game (false after bye or a red card)
  PlayerId id;
  double version = 19.0;   // client protocol version
  bool goalie = false;
  int type = 0;

  Vec2 pos{0.0, 0.0};
  Vec2 vel{0.0, 0.0};
  Vec2 accel{0.0, 0.0};
  // Turn and turn_neck change the current angles at once; the committed ones (what commands and
  // sensors use as reference) follow at the next movement step. Degrees; body global, neck relative.
  double body = 0.0;
  double neck = 0.0;
  double body_committed = 0.0;
  double neck_committed = 0.0;

  ViewWidth view_width = ViewWidth::Normal;
  bool view_high = true;
  bool synch_see = false;
  bool gaussian_see = false;
  double focus_dist = 0.0;  // spec 3.7
  double focus_dir = 0.0;   // degrees relative to the neck

  double stamina = 8000.0;
  double effort = 1.0;
  double recovery = 1.0;
  double capacity = 130600.0;

  CommandCounters counters;
  ArmState arm;
  std::optional<PlayerId> attention;  // attentionto target
  EarState ear;
  std::array<int, 2> hear_capacity{1, 1};  // own team, opponents

  int tackle_cycles = 0;       // remaining tackle freeze
  int foul_charged_cycles = 0; // remaining foul freeze
  int yellow_cards = 0;
  Card card = Card::None;
  int catch_ban = 0;           // cycles until the next catch is allowed
  int goalie_moves = 0;        // moves made while holding the ball in the current free kick
  // `flags` collects what happens during a cycle (commands, then the step). Right after step() it
  // describes the cycle that just ended (read it for sense_body collisions and the game-log state);
  // the next command or step starts it afresh. `shown_flags` is a copy taken at the end of step().
  CycleFlags flags;
  CycleFlags shown_flags;
  CommandSlots slots;

  bool kickedLastCycle() const { return slots.kick_cycles >= 0; }  // fullstate `k`
  bool tackling() const { return tackle_cycles > 0; }              // see/fullstate `t`
};

struct GameState {
  std::array<std::string, 2> team_names;  // empty = no team yet
  std::array<int, 2> score{0, 0};
  std::array<int, 2> penalty_score{0, 0};
  std::array<int, 2> penalty_miss{0, 0};
  std::optional<Side> penalty_winner;  // only from pen_random_winner's coin toss (the log name's 'w')
  PlayMode play_mode = PlayMode::BeforeKickOff;
  int time = 0;
  int stoppage = 0;       // cycles since `time` last changed (spec 2.4)
  int half = 1;           // 1, 2 = normal halves; 3, 4 = extra halves
  bool game_over = false;
};

struct WorldState {
  BallState ball;
  std::array<PlayerState, kMaxPlayers> players;
  GameState game;
  std::optional<PlayerId> ball_holder;  // goalie holding the ball after a catch

  PlayerState& player(PlayerId id) { return players[id.index()]; }
  const PlayerState& player(PlayerId id) const { return players[id.index()]; }
};

// --- things a step or a command produced, for server-io to deliver ---

// A say that hear delivery must route (spec 8.2). `position` is the speaker's position when it spoke.
struct SayMessage {
  PlayerId speaker;
  Vec2 position{0.0, 0.0};
  std::string text;
  int time = 0;
};

// A player switched to a new heterogeneous type (announced to teammates with the type, to opponents
// without it; logged as `(change_player_type SIDE UNUM TYPE)`).
struct PlayerTypeChange {
  PlayerId player;
  int type = 0;
};

struct SimEvents {
  // Referee announcements in emission order, the text after `(hear T referee `: "kick_off_l",
  // "goal_l_1", "play_on", "goalie_catch_ball_l", "yellow_card_l_5", "half_time", "time_up", ...
  // Each goes out with the time current when it was emitted (`referee_times`, parallel vector).
  std::vector<std::string> referee;
  std::vector<int> referee_times;
  std::vector<SayMessage> says;
  std::vector<PlayerTypeChange> type_changes;
  std::vector<std::string> trainer_says;  // trainer `(say MSG)`: `(hear T coach "MSG")` for players in range
  bool empty() const { return referee.empty() && says.empty() && type_changes.empty() && trainer_says.empty(); }
};

}  // namespace pg::server
