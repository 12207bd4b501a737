#pragma once
// What the server's sensor messages say, as plain data and before any interpretation: the output of
// SensorParser and the input of WorldModel. Keeping the two apart lets the parser be tested against
// captured traffic and the model be fed hand-made observations.
//
// All angles are as on the wire: degrees relative to the observer's head (see) or body (hear), positive
// towards +y. Nothing here depends on the side we play on.
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "common/geom/side.h"
#include "common/params/player_param.h"
#include "common/params/player_type.h"
#include "common/params/server_param.h"
#include "common/protocol/play_mode.h"

namespace pg {

enum class ViewWidth { Narrow, Normal, Wide };
// Full view angle in synch-see mode (forced for protocol >= 18): 60 / 120 / 180 degrees.
double viewAngleDeg(ViewWidth width);
std::string_view toString(ViewWidth width);

// ---- see -------------------------------------------------------------------------------------------

// A flag or goal with a name: index into landmarks() (common/field/landmarks.h).
struct SeenLandmark {
  int index = -1;
  double dist = 0.0;
  double dir = 0.0;
  std::optional<double> dist_chg;  // only within flag_chg_far_length (20 m), probabilistically to 40 m
  std::optional<double> dir_chg;
};

// The anonymous close forms (F) and (G): behind the observer, within visible_distance.
struct CloseLandmark {
  bool goal = false;
  double dist = 0.0;
  double dir = 0.0;
};

struct SeenLine {
  int index = -1;  // into fieldLines(): l, r, t, b
  double dist = 0.0;
  double dir = 0.0;
};

struct SeenBall {
  double dist = 0.0;
  double dir = 0.0;
  std::optional<double> dist_chg;
  std::optional<double> dir_chg;
  bool close_form = false;  // (B): out of the view cone but within visible_distance
};

struct SeenPlayer {
  std::string team;  // empty when not shown ((p) or (P)); team names are <= 15 chars (no heap use)
  int unum = 0;      // 0 when not shown
  bool goalie = false;
  double dist = 0.0;
  double dir = 0.0;
  std::optional<double> dist_chg;
  std::optional<double> dir_chg;
  std::optional<double> body_dir;  // other's body relative to our head
  std::optional<double> head_dir;  // other's head relative to our head
  std::optional<double> point_dir;
  bool tackling = false;   // flag t
  bool kicked = false;     // flag k
  bool close_form = false; // (P)
};

struct VisualObservation {
  int time = 0;
  std::vector<SeenLandmark> landmarks;
  std::vector<CloseLandmark> close_landmarks;
  std::vector<SeenLine> lines;
  std::optional<SeenBall> ball;
  std::vector<SeenPlayer> players;
};

// ---- sense_body ----------------------------------------------------------------------------------

enum class Card { None, Yellow, Red };

struct BodySense {
  int time = 0;
  bool high_quality = true;
  ViewWidth view_width = ViewWidth::Normal;
  double stamina = 0.0;
  double effort = 0.0;
  double capacity = 0.0;
  double speed = 0.0;      // |vel| quantised to 0.01
  double speed_dir = 0.0;  // velocity direction relative to the HEAD (truncated)
  double head_angle = 0.0; // neck angle relative to the body (truncated)
  int kick_count = 0, dash_count = 0, turn_count = 0, say_count = 0, turn_neck_count = 0;
  int catch_count = 0, move_count = 0, change_view_count = 0, change_focus_count = 0;
  int arm_movable = 0, arm_expires = 0, pointto_count = 0;
  double arm_target_dist = 0.0, arm_target_dir = 0.0;
  std::optional<Side> attention_side;  // focus target
  int attention_unum = 0;
  int attention_count = 0;
  int tackle_expires = 0, tackle_count = 0;
  bool collided_ball = false, collided_player = false, collided_post = false;
  int foul_charged = 0;
  Card card = Card::None;
  double focus_dist = 0.0, focus_dir = 0.0;  // v18+
};

// ---- hear ----------------------------------------------------------------------------------------

enum class HearSender { Referee, Self, Teammate, Opponent, OnlineCoachLeft, OnlineCoachRight, Trainer };

// A referee message, decoded as far as it can be without knowing our side.
struct RefereeEvent {
  std::optional<PlayMode> play_mode;  // a play-mode change (goal_S_N gives GoalLeft/GoalRight)
  std::optional<Side> goal_side;      // goal_S_N
  int goal_count = 0;                 // N of goal_S_N: the scoring side's new total
  std::optional<Side> card_side;      // yellow_card_S_N / red_card_S_N
  int card_unum = 0;
  Card card = Card::None;
};

struct HearMessage {
  int time = 0;
  HearSender sender = HearSender::Referee;
  double dir = 0.0;    // teammate/opponent: direction relative to our body
  int unum = 0;        // teammate: speaker's number
  bool partial = false;// (hear T our U) without a message (partial ear)
  std::string text;    // the message (quotes removed), or the referee's word
  RefereeEvent referee;
};

// ---- connection and parameters -------------------------------------------------------------------

struct InitReply {
  bool reconnect = false;  // (reconnect SIDE MODE) has no unum
  Side side = Side::Left;
  int unum = 0;
  PlayMode play_mode = PlayMode::Unknown;
};

struct ServerParamMessage { ServerParam params; };
struct PlayerParamMessage { PlayerParam params; };
struct PlayerTypeMessage { PlayerType type; };
// (change_player_type UNUM TYPE) for a teammate, (change_player_type UNUM) for an opponent.
struct ChangePlayerType {
  int unum = 0;
  std::optional<int> type;
};
struct ThinkMessage {};
// (ok ...), (error ...), (warning ...), (score T A B) and anything else well-formed we do not act on.
struct ServerReply {
  enum class Kind { Ok, Error, Warning, Score, Other } kind = Kind::Other;
  std::string text;  // e.g. "illegal_command_form", "synch_see", "0 0 0"
};
// A datagram we could not read. The agent logs it and goes on.
struct MalformedMessage {
  std::string reason;
};

using SensorMessage = std::variant<MalformedMessage, VisualObservation, BodySense, HearMessage, InitReply,
                                   ServerParamMessage, PlayerParamMessage, PlayerTypeMessage, ChangePlayerType,
                                   ThinkMessage, ServerReply>;

}  // namespace pg
