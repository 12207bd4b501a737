#pragma once
// What an online coach of one protocol version receives. rcssserver 19 accepts an online coach of
// every version 5 <= V < 20 (5 when its init names none; below 5, and from 20 on, it answers
// `(error illegal_client_version)`), with one serializer and one init, visual and audio sender per
// family. The families, from its sources (serializeronlinecoachstdv*, initsenderonlinecoach,
// visualsendercoach, audio, coach, stadium):
//
//   family  versions  what it changed
//   5       5         `(init ok)`; no parameter messages, no substitutions; `(see TIME ...)` with long
//                     names; a player's say heard as (hear TIME (player TEAM UNUM) MSG); `(say MSG)`
//                     with a bare text, not during play_on
//   6       6         `(init SIDE ok)`
//   7       7         server_param/player_param/player_type (positional, as a v7 player) and the
//                     substitutions so far after the init, and every later one; `(see_global ...)`
//                     with short names; says heard as (hear TIME (p "TEAM" UNUM) "MSG"); say in the
//                     coach language
//   8       8-12      named parameters; pointing direction and " t" in see_global; a warning for a
//                     datagram without its NUL; the players' (clang (ver ...)) declarations
//   13      13        " k" in see_global; pointing and " t" in look
//   14      14-19     " f" (foul charged, not pointing), " r" and " y" (cards) in see_global
#include "common/params/server_param.h"
#include "server/core/world_state.h"
#include "server/sensors/message_buffer.h"

namespace pg::server {

class OnlineCoachSerializer {
 public:
  static constexpr double kDefaultVersion = 5.0;  // an init without (version V)
  static bool supported(double version) { return version >= 5.0 && version < 20.0; }
  // The serializer of a coach that sent (init TEAM (version V)); V must be supported.
  static const OnlineCoachSerializer& forVersion(double version);

  explicit constexpr OnlineCoachSerializer(int family) : family_(family) {}
  int family() const { return family_; }

  void init(Side side, MessageBuffer& out) const;
  bool getsParameters() const { return family_ >= 7; }
  // Substitutions: those made before the init, and the broadcast of each later one.
  bool getsTypeChanges() const { return family_ >= 7; }
  bool warnsUnterminated() const { return family_ >= 8; }
  // Before 7 `(say MSG)` carries a bare text; from 7 on a coach-language message.
  bool saysBareText() const { return family_ < 7; }
  // Told the coach-language versions its players declare: (clang (ver (p "TEAM" UNUM) MIN MAX)).
  bool hearsClangVersions() const { return family_ >= 8; }

  // The visual sent every cycle while the eye is on, the answer to (look), a player's say heard,
  // each for the coach of side `viewer` (the other team may go under a fixed name, coach_visual.h).
  void seeGlobal(const WorldState& world, const ServerParam& sp, Side viewer, MessageBuffer& out) const;
  void look(const WorldState& world, const ServerParam& sp, Side viewer, MessageBuffer& out) const;
  void hearOfSay(const WorldState& world, const ServerParam& sp, const SayMessage& say, Side viewer,
                 MessageBuffer& out) const;

 private:
  int family_;
};

}  // namespace pg::server
