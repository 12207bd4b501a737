// Connections: init, reconnect and bye (spec 1.2, 1.5), with the real server's error replies.
#include <cctype>
#include <cstdlib>
#include <string>

#include "server/core/simulation.h"

namespace pg::server {
namespace {

// Protocol versions whose dialects the sensors speak (rcssserver 19 hosts the same range; see
// server/sensors/player_serializer.h).
constexpr double kMinVersion = 7.0;
constexpr double kMaxVersionExclusive = 20.0;
constexpr std::size_t kMaxTeamName = 15;

bool isTeamNameChar(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '+';
}
bool isSpace(char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; }

std::string_view trimmed(std::string_view s) {
  if (const auto nul = s.find('\0'); nul != std::string_view::npos) s = s.substr(0, nul);
  while (!s.empty() && isSpace(s.front())) s.remove_prefix(1);
  return s;
}

// Parses a real number the way sscanf("%lf") does at the start of `s`; returns chars consumed (0 = none).
std::size_t scanDouble(std::string_view s, double& out) {
  const std::string copy(s.substr(0, 64));
  char* end = nullptr;
  out = std::strtod(copy.c_str(), &end);
  return static_cast<std::size_t>(end - copy.c_str());
}

// Parses an integer the way sscanf("%d") does at the start of `s` (optional sign, then digits; stops at
// the first other character); returns chars consumed (0 = none). Values beyond +-1e6 come back as 0:
// no uniform number, and no overflow.
std::size_t scanInt(std::string_view s, int& out) {
  std::size_t i = (!s.empty() && (s[0] == '+' || s[0] == '-')) ? 1 : 0;
  const std::size_t first_digit = i;
  long value = 0;
  while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) {
    if (value < 1000000) value = value * 10 + (s[i] - '0');
    ++i;
  }
  if (i == first_digit) return 0;
  if (value >= 1000000) value = 0;
  out = static_cast<int>(s[0] == '-' ? -value : value);
  return i;
}

}  // namespace

ConnectResult Simulation::connect(std::string_view team, bool goalie, double version) {
  ConnectResult result;
  result.mode = state_.game.play_mode;
  if ((!sp_.fixed_teamname_l.empty() && team == sp_.fixed_teamname_l) ||
      (!sp_.fixed_teamname_r.empty() && team == sp_.fixed_teamname_r)) {
    result.error = "(error conflict_with_fixed_teamname)";
    return result;
  }
  std::optional<Side> side;
  for (Side s : {Side::Left, Side::Right}) {
    std::string& name = state_.game.team_names[sideIndex(s)];
    if (name.empty()) {
      name = std::string(team);  // a failed init still claims the name, as on the real server
      side = s;
      break;
    }
    if (name == team) {
      side = s;
      break;
    }
  }
  if (!side) {
    result.error = "(error no_more_team)";
    return result;
  }
  // The next free uniform number: slots are used in connection order and never given back.
  int used = 0;
  bool has_goalie = false;
  for (const PlayerState& p : state_.players) {
    if (p.id.side != *side || !p.connected) continue;
    ++used;
    has_goalie = has_goalie || p.goalie;
  }
  const bool bad_version = !(version >= kMinVersion && version < kMaxVersionExclusive);
  if (used >= kTeamSize || (goalie && has_goalie) || bad_version) {
    result.error = "(error no_more_player_or_goalie_or_illegal_client_version)";
    return result;
  }
  const PlayerId id{*side, used + 1};
  PlayerState& p = state_.player(id);
  p = PlayerState{};
  p.id = id;
  p.connected = p.enabled = true;
  p.version = version;
  p.goalie = goalie;
  p.arm.timer = sp_.point_to_duration;
  recoverPlayer(p);
  placeAtBench(p);
  // Until the first step the committed body faces the opponent goal; the current body is 0, which
  // the first step commits (so afterwards both teams face global 0, spec 1.2).
  p.body = 0.0;
  p.body_committed = *side == Side::Left ? 0.0 : 180.0;
  p.synch_see = version >= 18.0;  // forced synch see for v18+ (spec 2.2)
  result.player = id;
  return result;
}

ConnectResult Simulation::reconnect(std::string_view team, int unum) {
  ConnectResult result;
  result.mode = state_.game.play_mode;
  if (state_.game.play_mode == PlayMode::PlayOn) {
    result.error = "(error cannot_reconnect_while_playon)";
    return result;
  }
  for (Side s : {Side::Left, Side::Right}) {
    if (state_.game.team_names[sideIndex(s)] != team || !teamEnabled(s) || unum < 1 || unum > kTeamSize) continue;
    PlayerState& p = state_.player({s, unum});
    if (p.card == Card::Red) {
      result.error = "(error red_carded_player)";
      return result;
    }
    p.connected = p.enabled = true;
    result.player = p.id;
    return result;
  }
  result.error = "(error no_such_team_or_player)";
  return result;
}

void Simulation::disconnect(PlayerId id) {
  PlayerState& p = state_.player(id);
  if (state_.ball_holder && *state_.ball_holder == id) clearBallCatcher();
  p.enabled = false;
  p.flags = CycleFlags{};
  placeAtBench(p);
}

bool Simulation::allPlayersConnected() const { return connectedCount() == kMaxPlayers; }

int Simulation::connectedCount() const {
  int n = 0;
  for (const PlayerState& p : state_.players) n += p.enabled ? 1 : 0;
  return n;
}

ConnectResult Simulation::handleInitDatagram(std::string_view datagram) {
  std::string_view msg = trimmed(datagram);
  ConnectResult fail;
  fail.mode = state_.game.play_mode;
  if (msg.substr(0, 6) == "(init ") {
    msg.remove_prefix(6);
    while (!msg.empty() && isSpace(msg.front())) msg.remove_prefix(1);
    std::size_t n = 0;
    while (n < msg.size() && n < kMaxTeamName && isTeamNameChar(msg[n])) ++n;
    if (n == 0) {
      fail.error = "(error illegal_teamname)";
      return fail;
    }
    const std::string team(msg.substr(0, n));
    msg.remove_prefix(n);
    while (!msg.empty() && isSpace(msg.front())) msg.remove_prefix(1);
    if (!msg.empty() && msg.front() != '(' && msg.front() != ')') {
      fail.error = "(error illegal_teamname_or_too_long_teamname)";
      return fail;
    }
    double version = 3.0;
    bool goalie = false;
    while (!msg.empty() && msg.front() != '(' ) msg.remove_prefix(1);
    while (!msg.empty() && msg.front() != ')') {
      if (msg.substr(0, 9) == "(version ") {
        std::string_view rest = msg.substr(9);
        while (!rest.empty() && isSpace(rest.front())) rest.remove_prefix(1);
        const std::size_t used = scanDouble(rest, version);
        rest.remove_prefix(used);
        while (!rest.empty() && isSpace(rest.front())) rest.remove_prefix(1);
        if (used == 0 || rest.empty() || rest.front() != ')') {
          fail.error = "(error illegal_command_form)";
          return fail;
        }
        msg = rest.substr(1);
      } else if (msg.substr(0, 8) == "(goalie)") {
        goalie = true;
        msg.remove_prefix(8);
      } else {
        fail.error = "(error illegal_command_form)";
        return fail;
      }
      while (!msg.empty() && isSpace(msg.front())) msg.remove_prefix(1);
    }
    return connect(team, goalie, version);
  }
  if (msg.substr(0, 11) == "(reconnect ") {
    if (state_.game.play_mode == PlayMode::PlayOn) {
      fail.error = "(error cannot_reconnect_while_playon)";
      return fail;
    }
    std::string_view rest = msg.substr(11);
    while (!rest.empty() && isSpace(rest.front())) rest.remove_prefix(1);
    std::size_t n = 0;
    while (n < rest.size() && !isSpace(rest[n])) ++n;
    const std::string team(rest.substr(0, n));
    rest.remove_prefix(n);
    while (!rest.empty() && isSpace(rest.front())) rest.remove_prefix(1);
    int unum = 0;
    if (scanInt(rest, unum) == 0) {  // rcssserver reads it with %d
      fail.error = "(error illegal_command_form)";
      return fail;
    }
    return reconnect(team, unum);
  }
  fail.error = "(error unknown_command)";
  return fail;
}

}  // namespace pg::server
