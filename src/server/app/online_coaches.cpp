// ServerApp: the online coaches (spec 1.5, rcssserver's OnlineCoach). A coach connects to olcoach_port
// with `(init TEAM [NAME] [(version V)])` for a team that has players, gets `(init SIDE ok)` and the
// parameter messages, and then talks to its own socket: look/check_ball/team_names, eye (see_global
// every cycle), change_player_type with the substitution limits, freeform say, done, bye. In synch
// mode a coach with its eye on gets (think) and is waited for like a player.
#include <cctype>
#include <cstdlib>
#include <ostream>

#include "server/app/server_app.h"
#include "server/sensors/coach_visual.h"

namespace pg::server {
namespace {

std::string_view withoutTerminator(std::string_view bytes) {
  if (const auto nul = bytes.find('\0'); nul != std::string_view::npos) bytes = bytes.substr(0, nul);
  while (!bytes.empty() && (bytes.back() == '\n' || bytes.back() == '\r')) bytes.remove_suffix(1);
  return bytes;
}

bool isSpace(char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; }

// rcssserver's scanf class [+-_a-zA-Z0-9]: '+' to '_' in ASCII, plus letters.
bool isNameChar(char c) { return (c >= '+' && c <= '_') || std::isalpha(static_cast<unsigned char>(c)) != 0; }

void skipSpace(std::string_view& s) {
  while (!s.empty() && isSpace(s.front())) s.remove_prefix(1);
}

std::string_view takeName(std::string_view& s, std::size_t max_len) {
  std::size_t n = 0;
  while (n < s.size() && n < max_len && isNameChar(s[n])) ++n;
  const std::string_view name = s.substr(0, n);
  s.remove_prefix(n);
  return name;
}

// The command name of a coach command: the run of [-0-9a-zA-Z.+*/?<>_] after '('.
std::string commandName(std::string_view s) {
  skipSpace(s);
  if (s.empty() || s.front() != '(') return {};
  s.remove_prefix(1);
  skipSpace(s);
  std::size_t n = 0;
  while (n < s.size() && (std::isalnum(static_cast<unsigned char>(s[n])) != 0 ||
                          std::string_view("-.+*/?<>_").find(s[n]) != std::string_view::npos))
    ++n;
  return std::string(s.substr(0, n));
}

struct CoachInit {
  std::string team;
  double version = 5.0;  // rcssserver's default online coach version
  std::string error;
};

CoachInit failed(std::string error) {
  CoachInit r;
  r.error = std::move(error);
  return r;
}

// `(init TEAM [NAME] [(version V)])` with the real server's error replies.
CoachInit parseCoachInit(std::string_view text) {
  CoachInit r;
  std::string_view s = text;
  skipSpace(s);
  if (s.substr(0, 5) != "(init") return failed("(error illegal_command_form)");
  s.remove_prefix(5);
  skipSpace(s);
  r.team = std::string(takeName(s, 15));
  if (r.team.empty()) return failed("(error illegal_command_form)");
  skipSpace(s);
  if (!s.empty() && s.front() != '(') {
    if (takeName(s, 127).empty()) return failed("(error illegal_command_form)");
    skipSpace(s);
    if (!s.empty() && s.front() != '(' && s.front() != ')')
      return failed("(error illegal_coachname_or_too_long_coachname)");
  }
  while (!s.empty() && s.front() != '(') s.remove_prefix(1);
  if (s.substr(0, 8) == "(version") {
    s.remove_prefix(8);
    const std::string number(s.substr(0, 64));
    char* end = nullptr;
    r.version = std::strtod(number.c_str(), &end);
    if (end == number.c_str()) return failed("(error illegal_command_form)");
    std::string_view rest = s.substr(static_cast<std::size_t>(end - number.c_str()));
    skipSpace(rest);
    if (rest.empty() || rest.front() != ')') return failed("(error illegal_command_form)");
    rest.remove_prefix(1);
    if (!rest.empty() && rest.front() != '(' && rest.front() != ')' && !isSpace(rest.front()))
      return failed("(error illegal_client_version)");
    if (r.version < 5.0) return failed("(error illegal_client_version)");
  }
  // rcssserver has serializers from v5 (its default) to v19; ours start at 7 (coach_visual.h).
  if (r.version < 7.0 || r.version >= 20.0) return failed("(error illegal_client_version)");
  return r;
}

// `(say (freeform "TEXT"))`: the TEXT, or nullopt for anything else.
std::optional<std::string> freeformText(std::string_view text) {
  const auto at = text.find("(freeform");
  if (at == std::string_view::npos) return std::nullopt;
  const auto open = text.find('"', at);
  const auto close = open == std::string_view::npos ? open : text.find('"', open + 1);
  if (close == std::string_view::npos) return std::nullopt;
  return std::string(text.substr(open + 1, close - open - 1));
}

}  // namespace

void ServerApp::onOnlineCoachPort(const UdpEndpoint& from, std::string_view bytes) {
  const std::string_view text = withoutTerminator(bytes);
  if (text.empty()) return;
  for (auto& c : olcoaches_)
    if (c && c->peer == from) return onOnlineCoachDatagram(c->side, bytes);
  initOnlineCoach(from, text);
}

void ServerApp::initOnlineCoach(const UdpEndpoint& from, std::string_view text) {
  const CoachInit init = parseCoachInit(text);
  if (!init.error.empty()) return olcoach_socket_->queue(init.error, from);
  const auto& names = sim_.state().game.team_names;
  std::optional<Side> side;
  for (Side s : {Side::Left, Side::Right})
    if (!names[static_cast<std::size_t>(sideIndex(s))].empty() && names[static_cast<std::size_t>(sideIndex(s))] == init.team)
      side = s;
  if (!side) return olcoach_socket_->queue("(error no_such_team)", from);
  auto& slot = olcoaches_[static_cast<std::size_t>(sideIndex(*side))];
  if (slot) return olcoach_socket_->queue("(error already_have_coach)", from);
  auto coach = std::make_unique<OnlineCoach>();
  coach->socket = UdpSocket::create();
  if (auto e = coach->socket->bind(opt_.host, 0)) return olcoach_socket_->queue("(error connection_failed)", from);
  coach->peer = from;
  coach->socket->connectTo(from);
  coach->side = *side;
  coach->version = init.version;
  const Side s = *side;
  poller_.add(coach->socket, [this, s](const UdpEndpoint&, std::string_view b) { onOnlineCoachDatagram(s, b); });
  slot = std::move(coach);
  out_ << "A new (v" << static_cast<int>(init.version) << ") online coach (" << init.team << ") connected.\n";
  buffer_.clear();
  buffer_.put("(init ").put(sideChar(s)).put(" ok)");
  slot->socket->queue(buffer_.view(), slot->peer);
  sendParameters(*slot, slot->version);
  for (const PlayerState& p : sim_.state().players) {
    if (!p.enabled || p.type == 0) continue;
    buffer_.clear();
    buffer_.put("(change_player_type ").putInt(p.id.unum);
    if (p.id.side == s) buffer_.spaceInt(p.type);
    buffer_.put(')');
    slot->socket->queue(buffer_.view(), slot->peer);
  }
}

void ServerApp::onOnlineCoachDatagram(Side side, std::string_view bytes) {
  OnlineCoach* coach = olcoaches_[static_cast<std::size_t>(sideIndex(side))].get();
  if (!coach || bytes.empty()) return;
  if (bytes.back() != '\0') coach->socket->queue("(warning message_not_null_terminated)", coach->peer);
  const std::string_view text = withoutTerminator(bytes);
  if (!text.empty()) executeOnlineCoach(*coach, text);
}

void ServerApp::executeOnlineCoach(OnlineCoach& coach, std::string_view text) {
  // One command per datagram, as rcssserver's OnlineCoach::parse_command.
  const std::string com = commandName(text);
  const auto reply = [&](std::string_view r) { coach.socket->queue(r, coach.peer); };
  if (com.empty()) return reply("(error illegal_command_form)");
  if (com == "check_ball" || com == "look" || com == "team_names") {
    for (const std::string& r : sim_.executeTrainerCommand("(" + com + ")").replies) reply(r);
  } else if (com == "eye") {
    std::string_view s = text.substr(text.find("eye") + 3);
    skipSpace(s);
    const std::string_view mode = s.substr(0, std::min(s.find_first_of(" ()"), s.size()));
    if (mode != "on" && mode != "off") return reply("(error illegal_command_form)");
    coach.eye = mode == "on";
    reply(coach.eye ? "(ok eye on)" : "(ok eye off)");
  } else if (com == "change_player_type") {
    int unum = 0, type = 0, used = 0;
    const std::string copy(text);
    if (std::sscanf(copy.c_str(), " ( change_player_type %d %d )%n", &unum, &type, &used) < 2)
      return reply("(error illegal_command_form)");
    reply(sim_.onlineCoachChangePlayerType(coach.side, unum, type));
    flushEvents();
  } else if (com == "say") {
    onlineCoachSay(coach, text);
  } else if (com == "done") {
    coach.done = true;
  } else if (com == "bye") {
    auto& slot = olcoaches_[static_cast<std::size_t>(sideIndex(coach.side))];
    poller_.remove(slot->socket.get());
    slot->socket->close();
    slot.reset();
  } else {
    reply("(error unknown_command)");
  }
}

// Only freeform messages are understood (rcssserver parses the whole coach language). They are not
// allowed in play_on, and at most say_coach_cnt_max are allowed per game.
void ServerApp::onlineCoachSay(OnlineCoach& coach, std::string_view text) {
  const auto reply = [&](std::string_view r) { coach.socket->queue(r, coach.peer); };
  const auto message = freeformText(text);
  if (!message) return reply("(error could_not_parse_say)");
  const ServerParam& sp = sim_.serverParam();
  if (sim_.state().game.play_mode == PlayMode::PlayOn) return reply("(error cannot_say_freeform_while_playon)");
  if (sp.say_coach_cnt_max >= 0 && coach.freeform_said >= sp.say_coach_cnt_max)
    return reply("(error said_too_many_freeform_messages)");
  ++coach.freeform_said;
  std::string msg = *message;
  if (static_cast<int>(msg.size()) > sp.say_coach_msg_size) msg.resize(static_cast<std::size_t>(sp.say_coach_msg_size));
  buffer_.clear();
  buffer_.put("(hear ").putInt(sim_.state().game.time).put(coach.side == Side::Left ? " online_coach_left" : " online_coach_right");
  buffer_.put(" (freeform \"").put(msg).put("\"))");
  for (std::size_t i = 0; i < clients_.size(); ++i)
    if (clients_[i] && sim_.state().players[i].enabled) clients_[i]->socket->queue(buffer_.view(), clients_[i]->peer);
  reply("(ok say)");
}

void ServerApp::sendOnlineCoachVisuals() {
  double built_for = 0.0;  // the version family the buffer holds (0: none yet)
  for (auto& c : olcoaches_) {
    if (!c || !c->eye) continue;
    const double family = c->version >= 13.0 ? 13.0 : c->version >= 8.0 ? 8.0 : 7.0;
    if (built_for != family) {
      buffer_.clear();
      buildSeeGlobal(sim_.state(), sim_.serverParam(), buffer_, family);
      built_for = family;
    }
    c->socket->queue(buffer_.view(), c->peer);
  }
}

void ServerApp::sendToOnlineCoaches(std::string_view text) {
  for (auto& c : olcoaches_)
    if (c) c->socket->queue(text, c->peer);
}

}  // namespace pg::server
