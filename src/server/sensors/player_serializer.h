#pragma once
// What a player client of one protocol version receives, in that version's dialect. rcssserver keeps
// one serializer (and one body, visual and audio sender) per protocol family and hosts every client
// of version 7 <= V < 20; so do we. The families, from rcssserver 19's sources:
//
//   family  versions  what it changed
//   7       7         hear with quoted text but no sender; positional server_param/player_param/
//                     player_type; sense_body without arm, focus and tackle; the v5 fullstate
//   8       8-11      named parameters (entries by their first version); sense_body arm, focus, tackle;
//                     hear "our UNUM" / "opp"; seen players carry the pointing direction and " t"
//   12      12        sense_body collision
//   13      13        sense_body stamina capacity; seen players " k" (kicked)
//   14      14-17     sense_body foul and card
//   18      18-19     sense_body change_focus count and focus_point; see fades by the player type's
//                     *_far_length parameters around the focus point (older clients: fixed lengths
//                     around the observer); (ok synch_see) at once after init
//
// Below 18 a client has no synch see at init: in synch mode it gets its see messages on rcssserver's
// send_step/4 visual ticks (see VisualTicks).
#include <string>
#include <string_view>

#include "common/params/player_param.h"
#include "common/params/player_type.h"
#include "common/params/server_param.h"
#include "server/core/world_state.h"
#include "server/sensors/message_buffer.h"

namespace pg::server {

inline constexpr double kMinPlayerVersion = 7.0;
inline constexpr double kMaxPlayerVersionExclusive = 20.0;
inline bool supportedPlayerVersion(double v) { return v >= kMinPlayerVersion && v < kMaxPlayerVersionExclusive; }

// Distances over which a seen object's details fade out (rcssserver's calcNo*Prob).
struct VisualFade {
  double flag_far = 0, flag_too_far = 0;  // a landmark's change fields
  double ball_far = 0, ball_too_far = 0;  // the ball's change fields
  double team_far = 0, team_too_far = 0;  // a player's team name
  double unum_far = 0, unum_too_far = 0;  // a player's uniform number (and body/head, change fields)
};

class PlayerSerializer {
 public:
  virtual ~PlayerSerializer() = default;

  // The serializer of a client that sent (init ... (version V)); V must be supported.
  static const PlayerSerializer& forVersion(double version);

  // The first protocol version of the family.
  virtual int family() const = 0;

  // --- init
  virtual std::string serverParam(const ServerParam& sp, int version) const;
  virtual std::string playerParam(const PlayerParam& pp, int version) const;
  virtual std::string playerType(const PlayerType& type, int version) const;
  bool synchSeeAtInit() const { return family() >= 18; }
  // rcssserver answers a datagram without its terminating NUL with a warning from version 8 on.
  bool warnsUnterminated() const { return family() >= 8; }

  // --- sense_body and fullstate
  void senseBody(const WorldState& world, const ServerParam& sp, const PlayerState& p, MessageBuffer& out) const;
  // rcssserver's v8 layout (v7 has its own, SerializerV7).
  virtual void fullstate(const WorldState& world, const ServerParam& sp, const PlayerState& me,
                         MessageBuffer& out) const;

  // --- see
  virtual VisualFade fade(const PlayerType& observer_type) const;
  // True when noise is measured from the focus point (v18+); before, from the observer itself.
  virtual bool focusPointNoise() const { return false; }
  // Whether a seen player's pointing direction is shown (v8+).
  virtual bool seesPointing() const { return false; }
  // The state flags after a seen player's numbers (" t", " k").
  virtual void seenPlayerState(const PlayerState& /*other*/, MessageBuffer& /*out*/) const {}

  // --- hear
  // A player's say heard by another player (dir in whole degrees relative to the listener's body).
  virtual void playerHear(int time, int dir, bool teammate, int unum, std::string_view text, MessageBuffer& out) const;
  void selfHear(int time, std::string_view text, MessageBuffer& out) const;
  // A bare-text say of an online coach (a coach before v7): (hear TIME online_coach_SIDE "MSG").
  void coachHear(int time, Side coach, std::string_view text, MessageBuffer& out) const;

 protected:
  virtual void senseBodyData(const WorldState& world, const ServerParam& sp, const PlayerState& p,
                             MessageBuffer& out) const;
  virtual void putBodyStamina(const PlayerState& p, MessageBuffer& out) const;
  virtual void putBodyCounts(const CommandCounters& c, MessageBuffer& out) const;
  // fullstate pieces (v8 layout)
  virtual void putFullstateCounts(const CommandCounters& c, MessageBuffer& out) const;
  virtual void putFullstatePlayerHead(const PlayerState& p, MessageBuffer& out) const;
  virtual void putFullstateFocus(const PlayerState& /*p*/, MessageBuffer& /*out*/) const {}
  virtual void putFullstateStamina(const PlayerState& p, MessageBuffer& out) const;
  virtual void putFullstateState(const PlayerState& /*p*/, MessageBuffer& /*out*/) const {}

  static void putArm(const PlayerState& p, const ServerParam& sp, MessageBuffer& out);
};

// Visual ticks for clients without synch see in synch mode. rcssserver's synch timer runs a virtual
// clock in 10 ms steps over a 300 ms window (the lcm of the steps): a step every 100 ms, a think at
// 60, 160 and 260 ms, and a visual tick every send_step/4 = 37.5 ms (at 40, 80, 120, 150, 190, 230,
// 270 and 300 ms). Each think phase therefore sees one tick before the step it ends (with the old
// time) and two, one or two ticks after it, by the phase's place in the window. A client sees on
// every visual_send_interval-th tick after it connected (normal 4, narrow 2, wide 8; halved for low
// quality). Our window starts with the first player that connects; where a player that connects
// while a game waits for its teams starts counting: app/see_places.h.
struct VisualTicks {
  static int afterStep(int window_phase) { return window_phase == 1 ? 1 : 2; }
  static constexpr int kBeforeStep = 1;
  // All the ticks between the think of place `window_phase` and the next think (3, 2, 3).
  static int ofPlace(int window_phase) { return kBeforeStep + afterStep(window_phase); }
  // The ticks from the think of place `from` to the next think of place `to` (none when equal).
  static int between(int from, int to) {
    int ticks = 0;
    for (int place = from; place != to; place = (place + 1) % 3) ticks += ofPlace(place);
    return ticks;
  }
};

// rcssserver's visual_send_interval of a client without synch see, in visual ticks.
int visualSendInterval(ViewWidth width, bool high_quality);

}  // namespace pg::server
