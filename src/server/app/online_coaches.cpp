// ServerApp: the online coaches (spec 1.5, rcssserver's OnlineCoach). A coach connects to olcoach_port
// with `(init TEAM [NAME] [(version V)])` for a team that has players, gets `(init SIDE ok)` and the
// parameter messages (each in its version's form, coach_serializer.h), and then talks to its own
// socket: look/check_ball/team_names, eye (see_global every cycle), change_player_type with the
// substitution limits, say (freeform; a bare text before v7), done, bye. In synch mode a coach with
// its eye on gets (think) and is waited for like a player.
#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <ostream>
#include <vector>

#include "server/app/server_app.h"
#include "server/sensors/coach_serializer.h"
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
  double version = OnlineCoachSerializer::kDefaultVersion;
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
    if (r.version < OnlineCoachSerializer::kDefaultVersion) return failed("(error illegal_client_version)");
  }
  // A version from 20 on has no serializer: refused after the team checks (initOnlineCoach).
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
  if (!OnlineCoachSerializer::supported(init.version)) return olcoach_socket_->queue("(error illegal_client_version)", from);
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
  const OnlineCoachSerializer& dialect = OnlineCoachSerializer::forVersion(init.version);
  buffer_.clear();
  dialect.init(s, buffer_);
  slot->socket->queue(buffer_.view(), slot->peer);
  if (!dialect.getsParameters()) return;
  sendParameters(*slot, slot->version);
  for (const PlayerState& p : sim_.state().players) {
    if (!p.enabled || p.type == 0) continue;
    buffer_.clear();
    buffer_.put("(change_player_type ").putInt(p.id.unum);
    if (p.id.side == s) buffer_.spaceInt(p.type);
    buffer_.put(')');
    slot->socket->queue(buffer_.view(), slot->peer);
  }
  for (std::size_t i = 0; i < clients_.size(); ++i) {
    const Client* c = clients_[i].get();
    if (c && (c->clang_min != 0 || c->clang_max != 0)) sendClangVersions(*slot, sim_.state().players[i], *c);
  }
}

void ServerApp::onOnlineCoachDatagram(Side side, std::string_view bytes) {
  OnlineCoach* coach = olcoaches_[static_cast<std::size_t>(sideIndex(side))].get();
  if (!coach || bytes.empty()) return;
  if (bytes.back() != '\0' && OnlineCoachSerializer::forVersion(coach->version).warnsUnterminated())
    coach->socket->queue("(warning message_not_null_terminated)", coach->peer);
  const std::string_view text = withoutTerminator(bytes);
  if (!text.empty()) executeOnlineCoach(*coach, text);
}

void ServerApp::executeOnlineCoach(OnlineCoach& coach, std::string_view text) {
  // One command per datagram, as rcssserver's OnlineCoach::parse_command.
  const std::string com = commandName(text);
  const auto reply = [&](std::string_view r) { coach.socket->queue(r, coach.peer); };
  if (com.empty()) return reply("(error illegal_command_form)");
  if (com == "look") {
    buffer_.clear();
    OnlineCoachSerializer::forVersion(coach.version).look(sim_.state(), sim_.serverParam(), coach.side, buffer_);
    reply(buffer_.view());
  } else if (com == "check_ball") {
    for (const std::string& r : sim_.executeTrainerCommand("(check_ball)").replies) reply(r);
  } else if (com == "team_names") {
    reply(teamNamesFor(coach.side));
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
    // rcssserver announces a granted substitution (to the players and the coaches) before its ok.
    const std::string answer = sim_.onlineCoachChangePlayerType(coach.side, unum, type);
    flushEvents();
    reply(answer);
  } else if (com == "say") {
    if (OnlineCoachSerializer::forVersion(coach.version).saysBareText()) onlineCoachBareSay(coach, text);
    else onlineCoachSay(coach, text);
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

// Only freeform messages are understood (rcssserver parses the whole coach language): a text longer
// than say_coach_msg_size does not parse. In play_on only within rcssserver's freeform windows, and
// at most as many as the team's budget allows (freeform_limits.h); the window is checked first, so a
// coach out of messages is told so only when it could otherwise have spoken. An accepted message
// waits in the coach's queue for the next step (sendCoachLanguage).
void ServerApp::onlineCoachSay(OnlineCoach& coach, std::string_view text) {
  const auto reply = [&](std::string_view r) { coach.socket->queue(r, coach.peer); };
  const auto message = freeformText(text);
  const ServerParam& sp = sim_.serverParam();
  if (!message || static_cast<int>(message->size()) > sp.say_coach_msg_size) return reply("(error could_not_parse_say)");
  const GameState& g = sim_.state().game;
  if (!freeformWindowOpen(g.play_mode, g.time, sim_.lastPlayOnStart(), sp))
    return reply("(error cannot_say_freeform_while_playon)");
  FreeformBudget& budget = freeform_budgets_[static_cast<std::size_t>(sideIndex(coach.side))];
  if (!budget.mayGo()) return reply("(error said_too_many_freeform_messages)");
  ++budget.said;
  coach.queued.push_back({*message, g.time});
  reply("(ok say)");
}

// rcssserver gives each team's coach say_coach_cnt_max more freeforms at the end of every normal
// game time's worth of cycles (freeform_limits.h), whether or not a coach is connected.
void ServerApp::awardFreeformMessages() {
  const GameState& g = sim_.state().game;
  if (!freeformAwardDue(g.time, g.stoppage, sim_.serverParam())) return;
  for (FreeformBudget& b : freeform_budgets_) b.award(sim_.serverParam());
}

// At the start of each step rcssserver says every queued coach-language message that may go (any
// outside play_on; in play_on those older than clang_mess_delay cycles; its per-cycle limit has no
// effect), in order: the coach's own players hear (hear TIME online_coach_SIDE (freeform "TEXT")),
// or (unsupported_clang) when the versions they declared do not cover freeform (7 or 8); the
// trainer with its ear on hears (hear TIME online_coach_SIDE "(freeform "TEXT")").
void ServerApp::sendCoachLanguage() {
  const WorldState& world = sim_.state();
  const int time = world.game.time;
  for (auto& c : olcoaches_) {
    if (!c) continue;
    const char* name = c->side == Side::Left ? " online_coach_left " : " online_coach_right ";
    std::size_t sent = 0;
    for (; sent < c->queued.size(); ++sent) {
      const OnlineCoach::Freeform& m = c->queued[sent];
      if (world.game.play_mode == PlayMode::PlayOn && time - m.time_recv < sim_.serverParam().clang_mess_delay) break;
      for (std::size_t i = 0; i < clients_.size(); ++i) {
        const PlayerState& p = world.players[i];
        const Client* client = clients_[i].get();
        if (!client || !p.enabled || p.id.side != c->side) continue;
        const int min = client->clang_min, max = client->clang_max;
        const bool understood = (min <= 7 && max >= 7) || (min <= 8 && max >= 8);
        buffer_.clear();
        buffer_.put("(hear ").putInt(time).put(name);
        if (understood) buffer_.put("(freeform \"").put(m.text).put("\"))");
        else buffer_.put("(unsupported_clang))");
        clients_[i]->socket->queue(buffer_.view(), clients_[i]->peer);
      }
      if (trainer_ && trainer_->ear) {
        buffer_.clear();
        buffer_.put("(hear ").putInt(time).put(name).put("\"(freeform \"").put(m.text).put("\")\")");
        trainer_->socket->queue(buffer_.view(), trainer_->peer);
      }
    }
    c->queued.erase(c->queued.begin(), c->queued.begin() + static_cast<std::ptrdiff_t>(sent));
  }
}

// rcssserver tells a team's online coach (v8+) which coach-language versions each player declared:
// at its init for every player that did, and later as each does.
void ServerApp::sendClangVersions(OnlineCoach& coach, const PlayerState& p, const Client& client) {
  if (!OnlineCoachSerializer::forVersion(coach.version).hearsClangVersions()) return;
  buffer_.clear();
  buffer_.put("(clang (ver ");
  // rcssserver names the player here by its real team name, also a player of the other team (at
  // the init the coach is told every player's declaration), fixed name or not.
  putShortPlayerName(sim_.state().game.team_names[static_cast<std::size_t>(sideIndex(p.id.side))], p, buffer_);
  buffer_.put(' ').putInt(client.clang_min).put(' ').putInt(client.clang_max).put("))");
  coach.socket->queue(buffer_.view(), coach.peer);
}

// A coach before v7 (rcssserver's "pre v7.0" say): `(say TEXT)` with TEXT of the characters
// [-0-9a-zA-Z ().+*/?<>_], cut to say_coach_msg_size (or without its closing parenthesis), heard by
// the players and the trainer at once (AuralSensor::coachSay); not in play_on, whatever the freeform
// windows. rcssserver does not count these messages, but it checks the team's budget (so a
// say_coach_cnt_max of 0 refuses them, and v7+ messages of an earlier coach of the team count).
void ServerApp::onlineCoachBareSay(OnlineCoach& coach, std::string_view text) {
  const auto reply = [&](std::string_view r) { coach.socket->queue(r, coach.peer); };
  const ServerParam& sp = sim_.serverParam();
  if (sim_.state().game.play_mode == PlayMode::PlayOn) return reply("(warning cannot_say_while_playon)");
  if (!freeform_budgets_[static_cast<std::size_t>(sideIndex(coach.side))].mayGo()) return reply("(error said_too_many_messages)");
  const std::string copy(text);
  std::vector<char> com(copy.size() + 1), msg(copy.size() + 1);
  if (std::sscanf(copy.c_str(), " ( %s %[-0-9a-zA-Z ().+*/?<>_]", com.data(), msg.data()) < 2)
    return reply("(error illegal_command_form)");
  std::string said(msg.data());
  if (static_cast<int>(said.size()) > sp.say_coach_msg_size) said.resize(static_cast<std::size_t>(std::max(sp.say_coach_msg_size, 0)));
  else if (!said.empty() && said.back() == ')') said.pop_back();
  aural_.coachSay(sim_.state(), coach.side, said, [this](PlayerId id, std::string_view t) { sendToPlayer(id.index(), t); });
  if (trainer_ && trainer_->ear) {
    buffer_.clear();
    buffer_.put("(hear ").putInt(sim_.state().game.time);
    buffer_.put(coach.side == Side::Left ? " online_coach_left \"" : " online_coach_right \"").put(said).put("\")");
    trainer_->socket->queue(buffer_.view(), trainer_->peer);
  }
  reply("(ok say)");
}

void ServerApp::sendOnlineCoachVisuals() {
  // One message serves every coach of a family unless a fixed team name makes the two sides'
  // messages differ.
  const ServerParam& sp = sim_.serverParam();
  const bool same_for_both = sp.fixed_teamname_l.empty() && sp.fixed_teamname_r.empty();
  int built_for = 0;  // the coach family the buffer holds (0: none yet)
  for (auto& c : olcoaches_) {
    if (!c || !c->eye) continue;
    const OnlineCoachSerializer& dialect = OnlineCoachSerializer::forVersion(c->version);
    if (!same_for_both || built_for != dialect.family()) {
      buffer_.clear();
      dialect.seeGlobal(sim_.state(), sp, c->side, buffer_);
      built_for = dialect.family();
    }
    c->socket->queue(buffer_.view(), c->peer);
  }
}

// rcssserver's Coach::team_names for an online coach: the other team under its fixed name when one
// is set (the trainer's answer, trainer_commands.cpp, has the real names).
std::string ServerApp::teamNamesFor(Side viewer) const {
  std::string out = "(ok team_names";
  for (Side team : {Side::Left, Side::Right}) {
    if (sim_.state().game.team_names[static_cast<std::size_t>(sideIndex(team))].empty()) continue;
    out += team == Side::Left ? " (team l " : " (team r ";
    out += shownTeamName(sim_.state(), sim_.serverParam(), team, viewer);
    out += ')';
  }
  return out + ")\n";  // rcssserver ends this answer with a newline
}

void ServerApp::sendToOnlineCoaches(std::string_view text) {
  for (auto& c : olcoaches_)
    if (c) c->socket->queue(text, c->peer);
}

}  // namespace pg::server
