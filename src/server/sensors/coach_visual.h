#pragma once
// What the trainer and the online coaches see: `(see_global TIME ...)` in global coordinates (goals,
// ball, then every enabled player with position, velocity, body and neck angles as truncated integer
// degrees, and from v8 the pointing direction and t/k/f/r/y flags), the `(ok look TIME ...)` answer,
// and what they hear of a player's say, as rcssserver 19 prints them for each coach protocol version.
//
// `viewer`: the side of the online coach that receives the message, nullopt for the trainer. An
// online coach sees and hears the other team under server::fixed_teamname_l/_r when that is set
// (rcssserver's fixedName: a tournament hides who the opponent is); its own team, and everything the
// trainer, the monitors and the logs get, keep the real names.
#include <optional>
#include <string>

#include "common/params/server_param.h"
#include "server/core/world_state.h"
#include "server/sensors/message_buffer.h"

namespace pg::server {

// The name under which `viewer` is shown `team`.
const std::string& shownTeamName(const WorldState& world, const ServerParam& sp, Side team, std::optional<Side> viewer);

// `version`: the coach's protocol version (5 <= version < 20). Before 7 the message is
// `(see TIME ...)` with long names ((goal r), (ball), (player TEAM UNUM)) and each player's
// numbers in the order position, body, neck, velocity. After the angles and pointing direction:
// v8+ " t" while tackling, v13+ else " k" after a kick, v14+ else " f" while foul-charged (not for
// a pointing player), then v14+ " r" or " y" for a red or yellow card.
void buildSeeGlobal(const WorldState& world, const ServerParam& sp, MessageBuffer& out, double version = 19.0,
                    std::optional<Side> viewer = std::nullopt);

// An online coach's `(ok look TIME ...)`: the objects of its see_global, but with rcssserver's look
// sender one family behind (7-12: neither pointing nor flags; 13+: pointing and " t", never " k").
void buildCoachLook(const WorldState& world, const ServerParam& sp, MessageBuffer& out, double version,
                    std::optional<Side> viewer = std::nullopt);

// rcssserver's short player name in coach messages: (p "TEAM" UNUM[ goalie]), without the type.
void putShortPlayerName(const std::string& team, const PlayerState& p, MessageBuffer& out);

// What the trainer and the online coaches hear of a player's say: (hear TIME (p "TEAM" UNUM[ goalie]) "MSG");
// for an online coach before 7, (hear TIME (player TEAM UNUM) MSG).
void buildCoachHearOfSay(const WorldState& world, const ServerParam& sp, const SayMessage& say, MessageBuffer& out,
                         double version = 19.0, std::optional<Side> viewer = std::nullopt);

}  // namespace pg::server
