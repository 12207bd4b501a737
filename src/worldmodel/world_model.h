#pragma once
// The player's belief about the game, built only from its own senses (never fullstate), in the team's
// OWN frame: we attack towards +x, our goal is at (-52.5, 0). Feed it every parsed message in arrival
// order and report the commands sent each cycle; query it when the server says (think).
//
// Per cycle (synch mode): hear(referee)* -> sense_body -> hear(players)* -> see? -> think.
// applyBodySense advances everything by one step (self by the reported speed and the commands sent,
// ball and players by their decay models), applySee then corrects what was seen. So every sense_body
// must be one simulator step: do not feed the reply to an explicit (sense_body) command.
// Player pointers and spans returned below stay valid only until the next apply*() call.
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <tuple>
#include <vector>

#include "common/geom/side.h"
#include "common/params/player_param.h"
#include "common/params/player_type.h"
#include "common/params/server_param.h"
#include "common/protocol/play_mode.h"
#include "worldmodel/command.h"
#include "worldmodel/ghost_removal.h"
#include "worldmodel/intercept.h"
#include "worldmodel/objects.h"
#include "worldmodel/sensor_messages.h"

namespace pg {

struct GameTime {
  int cycle = 0;     // the server's `time`
  int stoppage = 0;  // consecutive messages with an unchanged time (before kick-off, after a goal ...)
  bool operator==(const GameTime&) const = default;
};

// Who gets to the ball first, from one call.
struct BallRace {
  int self_cycles = -1;                    // -1 = not within the horizon
  const Player* fastest_teammate = nullptr;// excluding self
  int teammate_cycles = -1;
  const Player* fastest_opponent = nullptr;
  int opponent_cycles = -1;
  bool selfFastestOfTeam() const {
    return self_cycles >= 0 && (teammate_cycles < 0 || self_cycles <= teammate_cycles);
  }
  // Our team (self included) reaches it no later than their fastest.
  bool ourBall() const;
};

// What a player says in the cycle after a kick of its own took place (its sense_body's kick counter
// rose), so that others (above all the goalie, for the back-pass rule) learn of kicks they could not
// see. A kick command the server refused (ball not kickable, a mode without kicks) is never announced.
// Heard at time T, it tells of a kick made in cycle T - 2 (said in T - 1, heard one cycle later).
inline constexpr std::string_view kKickSay = "k";
inline constexpr int kKickSayDelay = 2;

// Who touched (kicked or tackled) the ball last, as far as this player can tell: its own kicks from
// its kick counter, others' from the k/t flags of a see near the ball, or, when the ball's motion
// changed in a see, the nearest player to it. Reset when the play mode changes (the referee's restart).
struct BallTouch {
  TeamRelation team = TeamRelation::Unknown;  // Unknown: nobody seen touching it since the restart
  bool by_self = false;
  int unum = 0;                               // 0 when not known
  int cycle = kNeverSeen;
  bool heard = false;                         // from a kicker's say (exact, unlike a far sight)
};

class WorldModel {
 public:
  explicit WorldModel(std::string team_name);
  void setGhostRemoval(GhostRemoval rule) { ghost_removal_ = rule; }
  GhostRemoval ghostRemoval() const { return ghost_removal_; }

  // ---- feeding ----
  void apply(const SensorMessage& message);  // dispatches; replies and malformed messages are ignored
  void applyInit(const InitReply& init);
  void applyServerParam(const ServerParam& sp);
  void applyPlayerParam(const PlayerParam& pp);
  void applyPlayerType(const PlayerType& type);
  void applyChangePlayerType(const ChangePlayerType& change);
  void applyBodySense(const BodySense& body);
  void applySee(const VisualObservation& see);
  void applyHear(const HearMessage& hear);
  void setGoalie(bool goalie);
  // The commands sent this cycle (call once per cycle, before or after (done)). Used to predict our own
  // motion and our own kicks until the next sensors arrive.
  void recordCommand(const CommandSet& sent);

  // ---- identity and game state ----
  const std::string& teamName() const { return team_name_; }
  Side side() const { return self_.side; }
  int unum() const { return self_.unum; }
  SideFrame frame() const { return SideFrame(self_.side); }
  GameTime time() const { return time_; }
  int cycle() const { return time_.cycle; }
  PlayMode playMode() const { return play_mode_; }  // as on the wire (l/r suffixes are global sides)
  bool isPlayOn() const { return play_mode_ == PlayMode::PlayOn; }
  bool isOurSetPlay() const { return isSetPlayFor(play_mode_, self_.side); }
  bool isTheirSetPlay() const { return isSetPlayFor(play_mode_, opposite(self_.side)); }
  // before_kick_off or after a goal: the modes in which (move) works for everyone.
  bool canMove() const;
  int ourScore() const { return our_score_; }
  int theirScore() const { return their_score_; }
  const ServerParam& serverParam() const { return sp_; }
  const PlayerParam& playerParam() const { return pp_; }
  const PlayerType& playerType(int id) const;  // type 0 for unknown ids
  bool initialised() const { return self_.unum > 0; }
  // The last teammate say we heard (time, unum, text), for the agent's communication.
  const std::optional<HearMessage>& lastTeammateMessage() const { return last_teammate_message_; }

  // ---- objects (own frame) ----
  const Self& self() const { return self_; }
  const Ball& ball() const { return ball_; }
  std::span<const Player> players() const { return players_; }  // everyone remembered, any team
  std::vector<const Player*> teammates() const;
  std::vector<const Player*> opponents() const;
  const Player* teammate(int unum) const;
  const Player* opponent(int unum) const;
  double ballConfidence() const { return ball_.confidence(time_.cycle); }
  bool ballKickable() const;   // by our last estimate of the relative ball position
  bool ballCatchable() const;  // goalie: in the catch area reach, in our penalty area, play on
  bool inOurPenaltyArea(const Vec2& p) const;

  // ---- predictions ----
  Vec2 ballPositionIn(int n) const;  // noise-free, from the current estimate
  Vec2 ballVelocityIn(int n) const;
  InterceptResult selfIntercept() const;
  InterceptResult playerIntercept(const Player& p, int max_cycles = kInterceptHorizon) const;
  BallRace ballRace() const;
  // Nearest remembered player of that team to the ball (Unknown = any player); confidence > 0 only.
  const Player* nearestToBall(TeamRelation team) const;
  double selfDistanceToBall() const { return (ball_.pos - self_.pos).norm(); }
  const BallTouch& lastBallTouch() const { return last_touch_; }
  // A goalie catch now would be a back pass: the ball was last touched by one of us (self included).
  bool ballLastTouchedByUs() const { return last_touch_.team == TeamRelation::Ours; }
  // Whether the last sense_body showed our kick of the cycle before executed (the kick counter rose).
  bool kickedLastStep() const { return kicked_last_step_; }

 private:
  void advancePlayers();
  void updateTime(int server_time);
  void localise(const VisualObservation& see);
  // Returns whether the sighting disagreed with the prediction from a recent one (the ball was moved).
  bool updateBallFromSee(const SeenBall& seen, int time);
  void updatePlayersFromSee(const VisualObservation& see);
  void fadeUnseenPlayers(int now);
  void removeGhostOpponents(int now);
  void noteBallTouches(const VisualObservation& see, bool ball_motion_changed);
  void applyReferee(const RefereeEvent& event);
  void setPlayMode(PlayMode mode);
  bool objectsMove() const;  // whether the server moves objects in the current mode
  InterceptInput interceptInputFor(const Player& p) const;

  std::string team_name_;
  GhostRemoval ghost_removal_ = GhostRemoval::Fade;
  ServerParam sp_;
  PlayerParam pp_;
  std::vector<PlayerType> types_;
  Self self_;
  Ball ball_;
  std::vector<Player> players_;
  int next_track_id_ = 1;
  GameTime time_;
  bool time_seen_ = false;
  PlayMode play_mode_ = PlayMode::BeforeKickOff;
  int our_score_ = 0;
  int their_score_ = 0;
  std::optional<HearMessage> last_teammate_message_;
  CommandSet last_sent_;        // commands of the current cycle, consumed by the next sense_body
  bool last_sent_valid_ = false;
  int last_sense_time_ = -1;
  long step_ = 0;  // sense_body count: simulator steps seen, including stoppage
  std::optional<BodySense> last_body_;
  bool see_shows_kicker_ = false;  // the see being applied shows a player kicking or tackling
  BallTouch last_touch_;
  bool kicked_last_step_ = false;
  int restart_cycle_ = kNeverSeen;  // cycle of the last restart (play mode other than play_on)
  // Shared by a cycle's intercept estimates; it only saves work (found by exact inputs, never stale),
  // hence mutable in the const queries.
  mutable InterceptCache intercept_cache_;

  // Scratch lists of updatePlayersFromSee, kept between sees so that a see does not allocate.
  struct Sighting {
    const SeenPlayer* seen;
    TeamRelation team;
    Vec2 pos;
    int track = -1;
  };
  std::vector<Sighting> sightings_;
  std::vector<char> taken_;
  std::vector<std::tuple<double, std::size_t, std::size_t>> pairs_;  // distance, sighting, track
};

}  // namespace pg
