#pragma once
// One `(show ...)` record of the game log (spec 10.1) as plain values, so that the same code writes
// it from the simulation, reads it back from a file, and can re-write what it read (round trip).
#include <array>
#include <optional>
#include <string>
#include <string_view>

#include "common/geom/side.h"
#include "common/params/server_param.h"
#include "server/core/world_state.h"
#include "server/sensors/message_buffer.h"

namespace pg::server {

// Bits of the player state mask in the game log.
namespace player_state_bits {
inline constexpr unsigned kStand = 0x1, kKick = 0x2, kKickFault = 0x4, kGoalie = 0x8, kCatch = 0x10,
                          kCatchFault = 0x20, kDiscard = 0x100, kBallCollide = 0x400, kPlayerCollide = 0x800,
                          kTackle = 0x1000, kTackleFault = 0x2000, kBackPass = 0x4000, kFreeKickFault = 0x8000,
                          kPostCollide = 0x10000, kFoulCharged = 0x20000, kYellowCard = 0x40000,
                          kRedCard = 0x80000, kIllegalDefense = 0x100000;
}

struct ShowPlayer {
  Side side = Side::Left;
  int unum = 0;
  int type = 0;
  unsigned state = 0;
  double x = 0, y = 0, vx = 0, vy = 0, body = 0, neck = 0;
  std::optional<std::array<double, 2>> arm;  // global pointing target
  bool view_high = true;
  double view_angle = 90;
  double focus_dist = 0, focus_dir = 0;
  double stamina = 0, effort = 0, recovery = 0, capacity = 0;
  std::optional<std::pair<Side, int>> focus;  // attentionto target
  std::array<int, 12> counts{};  // kick dash turn catch move turn_neck change_view say tackle pointto attentionto change_focus
};

struct ShowFrame {
  int time = 0;
  double bx = 0, by = 0, bvx = 0, bvy = 0;
  std::array<ShowPlayer, kMaxPlayers> players;
};

// The frame of the current world (values rounded as the real server logs them).
ShowFrame frameFromWorld(const WorldState& world, const ServerParam& sp);

// `(show ...)` text of a frame (version 6 layout; version 5 drops fp and the change_focus count).
void formatShow(const ShowFrame& frame, int log_version, MessageBuffer& out);

// Parses one `(show ...)` line (v5 or v6); nullopt with `error` set when it is malformed.
std::optional<ShowFrame> parseShow(std::string_view line, std::string* error = nullptr);

}  // namespace pg::server
