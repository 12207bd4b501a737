// Trainer (offline coach) commands (spec 1.5) with the real server's replies. Coordinates are global.
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "server/core/wire_angles.h"
#include "server/core/simulation.h"

namespace pg::server {
namespace {

bool isSpace(char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; }

// A tiny cursor over the datagram, reading scanf-like fields.
class Cursor {
 public:
  explicit Cursor(std::string_view s) : s_(s) {
    if (const auto nul = s_.find('\0'); nul != std::string_view::npos) s_ = s_.substr(0, nul);
  }
  void skipSpace() {
    while (!s_.empty() && isSpace(s_.front())) s_.remove_prefix(1);
  }
  bool literal(char c) {
    skipSpace();
    if (s_.empty() || s_.front() != c) return false;
    s_.remove_prefix(1);
    return true;
  }
  // A run of characters not in `stop` (and not space).
  std::string word(std::string_view stop = "()") {
    skipSpace();
    std::size_t n = 0;
    while (n < s_.size() && !isSpace(s_[n]) && stop.find(s_[n]) == std::string_view::npos) ++n;
    std::string w(s_.substr(0, n));
    s_.remove_prefix(n);
    return w;
  }
  // A command name as rcssserver's trainer reads it: the longest run of [-0-9a-zA-Z.+*/?<>_].
  std::string commandName() {
    skipSpace();
    const auto allowed = [](char ch) {
      return std::isalnum(static_cast<unsigned char>(ch)) != 0 || std::string_view("-.+*/?<>_").find(ch) != std::string_view::npos;
    };
    std::size_t n = 0;
    while (n < s_.size() && allowed(s_[n])) ++n;
    std::string w(s_.substr(0, n));
    s_.remove_prefix(n);
    return w;
  }
  std::string until(char stop) {
    const std::size_t n = std::min(s_.find(stop), s_.size());
    std::string w(s_.substr(0, n));
    s_.remove_prefix(n);
    return w;
  }
  bool number(double& out) {
    skipSpace();
    const std::string copy(s_.substr(0, 64));
    char* end = nullptr;
    out = std::strtod(copy.c_str(), &end);
    const auto used = static_cast<std::size_t>(end - copy.c_str());
    if (used == 0) return false;
    s_.remove_prefix(used);
    return true;
  }

 private:
  std::string_view s_;
};

std::string fmt(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

}  // namespace

// Like rcssserver's trainer, one datagram is one command: whatever follows it (a second command,
// a `(done)`) is not read.
TrainerResult Simulation::executeTrainerCommand(std::string_view datagram) {
  TrainerResult r;
  freshenFlags();
  auto reply = [&](std::string text) { r.replies.push_back(std::move(text)); };
  Cursor c(datagram);
  if (!c.literal('(')) {
    reply("(error illegal_command_form)");
    return r;
  }
  const std::string com = c.commandName();
  if (com.empty()) {
    reply("(error illegal_command_form)");
  } else if (com == "start") {
    startKickOff();
    reply("(ok start)");
  } else if (com == "change_mode") {
    const std::string mode = c.word();
    if (mode.empty()) return reply("(error illegal_command_form)"), r;
    const auto pm = parsePlayMode(mode);
    if (!pm || *pm == PlayMode::Unknown) return reply("(error illegal_mode)"), r;
    changePlayMode(*pm);
    reply("(ok change_mode)");
  } else if (com == "move") {
    // (move (OBJECT) X Y [ANG [VX VY]]): the ball takes a dummy angle before its velocity.
    if (!c.literal('(')) return reply("(error illegal_object_form)"), r;
    const std::string object = c.until(')');
    c.literal(')');
    double v[5] = {0, 0, 0, 0, 0};
    int n = 0;
    while (n < 5 && c.number(v[n])) ++n;
    bool finite = true;
    for (int i = 0; i < n; ++i) finite = finite && std::isfinite(v[i]);
    if (n < 2 || !finite) return reply("(error illegal_object_form)"), r;
    if (object == "ball") {
      clearBallCatcher();
      if (n == 2 || n == 3) state_.ball = BallState{Vec2(v[0], v[1]), Vec2(0, 0), Vec2(0, 0)};
      else if (n == 5) state_.ball = BallState{Vec2(v[0], v[1]), Vec2(v[3], v[4]), Vec2(0, 0)};
      else return reply("(error illegal_command_form)"), r;
    } else {
      std::istringstream in(object);
      std::string head, team;
      int unum = 0;
      in >> head >> team >> unum;
      if (head != "player" || unum < 1 || unum > kTeamSize) return reply("(error illegal_object_form)"), r;
      if (!team.empty() && team.front() == '"') team = team.substr(1, team.size() - 2);
      if (n == 4) return reply("(error illegal_command_form)"), r;
      for (Side s : {Side::Left, Side::Right}) {
        if (state_.game.team_names[sideIndex(s)] != team) continue;
        PlayerState& p = state_.player({s, unum});
        p.pos = Vec2(v[0], v[1]);
        if (n >= 3) p.body = p.body_committed = normalizeDeg(std::clamp(v[2], sp_.minmoment, sp_.maxmoment));
        if (n == 5) p.vel = Vec2(v[3], v[4]);
        collisions();
        break;
      }
    }
    reply("(ok move)");
  } else if (com == "recover") {
    recoverAll();
    reply("(ok recover)\n");
  } else if (com == "ear" || com == "eye") {
    const std::string mode = c.word();
    if (mode != "on" && mode != "off") return reply("(error illegal_command_form)"), r;
    const bool on = mode == "on";
    if (com == "ear") r.ear = trainer_ear_ = on;
    else r.eye = trainer_eye_ = on;
    reply("(ok " + com + " " + mode + ")");
  } else if (com == "look") {
    std::string out = "(ok look " + std::to_string(state_.game.time) + " ((g r) 52.5 0) ((g l) -52.5 0) ((b) " +
                      fmt(state_.ball.pos.x()) + " " + fmt(state_.ball.pos.y()) + " " + fmt(state_.ball.vel.x()) +
                      " " + fmt(state_.ball.vel.y()) + ")";
    for (const PlayerState& p : state_.players) {
      if (!p.enabled) continue;
      out += " ((p \"" + state_.game.team_names[sideIndex(p.id.side)] + "\" " + std::to_string(p.id.unum) +
             (p.goalie ? " goalie" : "") + ") " + fmt(p.pos.x()) + " " + fmt(p.pos.y()) + " " + fmt(p.vel.x()) + " " +
             fmt(p.vel.y()) + " " + std::to_string(truncatedWireDegrees(p.body_committed)) + " " +
             std::to_string(truncatedWireDegrees(p.neck_committed)) + (p.tackling() ? " t" : "") + ")";
    }
    reply(out + ")");
  } else if (com == "check_ball") {
    const Vec2 b = state_.ball.pos;
    const double line = ServerParam::kPitchLength * 0.5 + sp_.ball_size;
    const double mouth = (sp_.goal_width + ServerParam::kGoalPostRadius) * 0.5;
    std::string where = "in_field";
    if (std::fabs(b.x()) > line && std::fabs(b.x()) < line + ServerParam::kGoalDepth && std::fabs(b.y()) <= mouth)
      where = b.x() < 0 ? "goal_l" : "goal_r";
    else if (std::fabs(b.x()) > line || std::fabs(b.y()) > ServerParam::kPitchWidth * 0.5 + sp_.ball_size)
      where = "out_of_field";
    reply("(ok check_ball " + std::to_string(state_.game.time) + " " + where + ")");
  } else if (com == "team_names") {
    std::string out = "(ok team_names";
    if (!state_.game.team_names[0].empty()) out += " (team l " + state_.game.team_names[0] + ")";
    if (!state_.game.team_names[1].empty()) out += " (team r " + state_.game.team_names[1] + ")";
    reply(out + ")\n");
  } else if (com == "change_player_type") {
    const std::string team = c.word();
    double unum = 0, type = 0;
    if (team.empty() || !c.number(unum) || !c.number(type)) return reply("(error illegal_command_form)"), r;
    std::optional<Side> side;
    for (Side s : {Side::Left, Side::Right})
      if (state_.game.team_names[sideIndex(s)] == team) side = s;
    if (!side) return reply("(warning no_team_found)"), r;
    if (type < 0 || type >= static_cast<double>(types_.size())) return reply("(error out_of_range_player_type)"), r;
    if (unum < 1 || unum > kTeamSize || !state_.player({*side, static_cast<int>(unum)}).connected)
      return reply("(warning no_such_player)"), r;
    changePlayerType({*side, static_cast<int>(unum)}, static_cast<int>(type));
    reply("(ok change_player_type " + team + " " + std::to_string(static_cast<int>(unum)) + " " +
          std::to_string(static_cast<int>(type)) + ")");
  } else if (com == "say") {
    // The message runs to the last ')' (quotes kept out), limited to say_coach_msg_size.
    std::string msg = c.until('\0');
    const auto close = msg.rfind(')');
    if (close == std::string::npos) return reply("(error illegal_command_form)"), r;
    msg = msg.substr(0, close);
    while (!msg.empty() && isSpace(msg.front())) msg.erase(msg.begin());
    if (msg.size() >= 2 && msg.front() == '"' && msg.back() == '"') msg = msg.substr(1, msg.size() - 2);
    if (msg.empty()) return reply("(error illegal_command_form)"), r;
    if (static_cast<int>(msg.size()) > sp_.say_coach_msg_size) msg.resize(static_cast<std::size_t>(sp_.say_coach_msg_size));
    events_.trainer_says.push_back(msg);
    reply("(ok say)");
  } else if (com == "done") {
    r.done = true;
  } else {
    reply("(error unknown_command)");
  }
  return r;
}

}  // namespace pg::server
