#pragma once
// What the player believes about itself, the ball and the other players, in the team's OWN frame
// (we attack towards +x). Each object remembers when it was last seen; confidence decays linearly
// to 0 over 100 cycles without a sighting.
#include <optional>

#include "common/geom/vector2.h"
#include "common/params/player_type.h"
#include "common/params/server_param.h"
#include "worldmodel/sensor_messages.h"

namespace pg {

inline constexpr int kNeverSeen = -1000000;
inline constexpr double kConfidenceHorizon = 100.0;  // cycles until an unseen object counts as unknown

inline double confidenceAt(int last_seen_cycle, int now) {
  if (last_seen_cycle == kNeverSeen) return 0.0;
  const double c = 1.0 - static_cast<double>(now - last_seen_cycle) / kConfidenceHorizon;
  return c < 0.0 ? 0.0 : (c > 1.0 ? 1.0 : c);
}

struct MobileObject {
  Vec2 pos = Vec2::Zero();
  Vec2 vel = Vec2::Zero();
  int last_seen_cycle = kNeverSeen;      // server time of the last see that showed it
  int vel_seen_cycle = kNeverSeen;       // ... that gave its velocity (distchg/dirchg)
  long last_seen_step = -1;              // sensor step counter at that see (advances in stoppage too)
  double pos_error = 100.0;              // rough 1-sigma position uncertainty [m], grows between sights

  bool everSeen() const { return last_seen_cycle != kNeverSeen; }
  double confidence(int now) const { return confidenceAt(last_seen_cycle, now); }
};

struct Ball : MobileObject {
  // Ball positions relative to self are more accurate than the absolute ones; kept for kicking.
  Vec2 rel_pos = Vec2::Zero();   // ball - self, own frame
  double seen_dist = 1000.0;     // distance in the last see
};

enum class TeamRelation { Ours, Theirs, Unknown };

struct Player : MobileObject {
  TeamRelation team = TeamRelation::Unknown;
  int unum = 0;                  // 0 = not known (tracked anonymously by track_id)
  int track_id = 0;              // stable id given by the tracker
  bool goalie = false;
  std::optional<AngleDeg> body;  // own frame, if seen with body direction
  std::optional<AngleDeg> head;
  int body_seen_cycle = kNeverSeen;
  bool tackling = false;
  bool kicked = false;
  int type_id = -1;              // heterogeneous type if announced (teammates only), else -1
};

struct CommandCounters {
  int kick = 0, dash = 0, turn = 0, say = 0, turn_neck = 0, catch_count = 0, move = 0, change_view = 0;
  int tackle = 0, pointto = 0;
};

struct Self : MobileObject {
  Side side = Side::Left;
  int unum = 0;
  bool goalie = false;
  AngleDeg body;                 // own frame
  AngleDeg neck;                 // relative to body, in [-90, 90]
  AngleDeg head() const { return body + neck; }
  double body_error = 180.0;     // rough uncertainty of body [deg]
  int pose_seen_cycle = kNeverSeen;  // last cycle localised from a see (last_seen_cycle mirrors it)

  double stamina = 8000.0;
  double effort = 1.0;
  double recovery = 1.0;         // not sent; estimated from stamina history (never rises within a half)
  double capacity = 130600.0;
  ViewWidth view_width = ViewWidth::Normal;
  CommandCounters counters;
  int tackle_expires = 0;
  int foul_charged = 0;
  Card card = Card::None;
  bool collided_ball = false, collided_player = false, collided_post = false;
  int catch_ban = 0;             // cycles until catch is allowed again (our own bookkeeping)

  PlayerType type;               // current heterogeneous type (type 0 until changed)

  double kickableArea(const ServerParam& sp) const { return type.kickableArea(sp); }
  double catchableAreaLength(const ServerParam& sp) const { return type.catchableAreaLengthMax(sp); }
};

}  // namespace pg
