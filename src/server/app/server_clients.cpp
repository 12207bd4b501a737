// ServerApp: everything that arrives from a client (spec 1): the init port, the per-client sockets,
// the trainer and the online coach ports.
#include <cstdio>
#include <cstdlib>
#include <ostream>

#include "common/params/param_io.h"
#include "common/sexp/sexp_reader.h"
#include "server/app/server_app.h"
#include "server/sensors/body_sensor.h"
#include "server/sensors/player_serializer.h"

namespace pg::server {
namespace {

std::string_view withoutTerminator(std::string_view bytes) {
  if (const auto nul = bytes.find('\0'); nul != std::string_view::npos) bytes = bytes.substr(0, nul);
  while (!bytes.empty() && (bytes.back() == '\n' || bytes.back() == '\r')) bytes.remove_suffix(1);
  return bytes;
}

std::string_view trimmedFront(std::string_view text) {
  while (!text.empty() && (text.front() == ' ' || text.front() == '\t')) text.remove_prefix(1);
  return text;
}

bool startsWith(std::string_view text, std::string_view prefix) {
  return trimmedFront(text).substr(0, prefix.size()) == prefix;
}

// True when one of the datagram's top-level expressions is `(done)` or `(bye)`: either ends the
// client's think phase (a bye'd player is not waited for).
bool endsThinkPhase(std::string_view text) {
  if (text.find("done") == std::string_view::npos && text.find("bye") == std::string_view::npos) return false;
  thread_local sexp::Document doc;
  if (doc.parse(text)) return false;
  for (sexp::Node n : doc.root())
    if (n.isList() && n.size() == 1 && (n.head() == "done" || n.head() == "bye")) return true;
  return false;
}

// `(version V)` anywhere in an init message; `fallback` when absent or malformed.
double initVersion(std::string_view text, double fallback) {
  const auto at = text.find("(version ");
  if (at == std::string_view::npos) return fallback;
  const std::string number(text.substr(at + 9, 32));
  char* end = nullptr;
  const double v = std::strtod(number.c_str(), &end);
  return end == number.c_str() ? fallback : v;
}

}  // namespace

void ServerApp::onInitPort(const UdpEndpoint& from, std::string_view bytes) {
  const std::string_view text = withoutTerminator(bytes);
  if (text.empty()) return;
  if (const auto it = client_of_peer_.find(from);
      it != client_of_peer_.end() && !startsWith(text, "(init") && !startsWith(text, "(reconnect")) {
    sendToPlayer(it->second, "(error only_init_allowed_on_init_port)");
    return;
  }
  if (const auto it = client_of_peer_.find(from); it != client_of_peer_.end() && startsWith(text, "(init")) {
    // The same init again from the same socket: the welcome was lost on the way (UDP), so the player
    // asks again. It gets the welcome again instead of a second seat that nobody would ever use (a
    // new player that never moves, and one teammate fewer at the end of the team).
    Client& known = *clients_[static_cast<std::size_t>(it->second)];
    const PlayerId id = PlayerId::fromIndex(it->second);
    if (known.init_text == text && sim_.state().player(id).connected) {
      sendWelcome(known, id, false, sim_.state().game.play_mode);
      flushEvents();
      return;
    }
  }
  const bool held = holdingForTeams();  // before this init, which may be the one the hold waits for
  const ConnectResult result = sim_.handleInitDatagram(text);
  if (!result.ok()) {
    init_socket_->queue(result.error, from);
    flushEvents();
    return;
  }
  const PlayerId id = *result.player;
  const int index = id.index();
  if (clients_[static_cast<std::size_t>(index)]) dropClient(index);  // a reconnect replaces the old client
  auto client = std::make_unique<Client>();
  client->socket = UdpSocket::create();
  if (auto e = client->socket->bind(opt_.host, 0)) {
    err_ << "soccer_server: cannot open a client socket: " << *e << '\n';
    sim_.disconnect(id);
    init_socket_->queue("(error connection_failed)", from);
    return;
  }
  client->peer = from;
  client->init_text = std::string(text);
  client->socket->connectTo(from);
  if (window_phase_ < 0) window_phase_ = 0;  // the visual tick window starts with the first player
  if (const PlayerState& p = sim_.state().player(id); held && !p.synch_see)
    client->visual_count = see_places_.startCount(index, window_phase_, visualSendInterval(p.view_width, p.view_high));
  poller_.add(client->socket, [this, index](const UdpEndpoint&, std::string_view b) { onPlayerDatagram(index, b); });
  clients_[static_cast<std::size_t>(index)] = std::move(client);
  client_of_peer_[from] = index;
  if (rcl_) rcl_->received(sim_.state().game, playerLabel(id), text);
  sendWelcome(*clients_[static_cast<std::size_t>(index)], id, startsWith(text, "(reconnect"), result.mode);
  flushEvents();
}

void ServerApp::sendWelcome(Client& client, PlayerId id, bool reconnect, PlayMode mode) {
  const PlayerState& me = sim_.state().player(id);
  buffer_.clear();
  if (reconnect) buffer_.put("(reconnect ").put(sideChar(id.side)).put(' ').put(toString(mode)).put(')');
  else buffer_.put("(init ").put(sideChar(id.side)).spaceInt(id.unum).put(' ').put(toString(mode)).put(')');
  client.socket->queue(buffer_.view(), client.peer);
  sendParameters(client, me.version);
  for (const PlayerState& other : sim_.state().players) {
    if (!other.enabled || other.id == id || other.type == 0) continue;
    buffer_.clear();
    buffer_.put("(change_player_type ").putInt(other.id.unum);
    if (other.id.side == id.side) buffer_.spaceInt(other.type);
    buffer_.put(')');
    client.socket->queue(buffer_.view(), client.peer);
  }
  if (PlayerSerializer::forVersion(me.version).synchSeeAtInit()) client.socket->queue("(ok synch_see)", client.peer);
}

void ServerApp::sendParameters(Client& client, double version) {
  const int v = static_cast<int>(version);
  if (v >= 8) {
    // From version 8 on every client gets the named form, entries by the version they came in.
    client.socket->queue(serializeServerParam(sim_.serverParam(), v), client.peer);
    client.socket->queue(serializePlayerParam(sim_.playerParam(), v), client.peer);
    for (const PlayerType& t : sim_.playerTypes()) client.socket->queue(serializePlayerType(t, v), client.peer);
    return;
  }
  // Version 7: values only (the same for players and coaches).
  const PlayerSerializer& s = PlayerSerializer::forVersion(version);
  client.socket->queue(s.serverParam(sim_.serverParam(), v), client.peer);
  client.socket->queue(s.playerParam(sim_.playerParam(), v), client.peer);
  for (const PlayerType& t : sim_.playerTypes()) client.socket->queue(s.playerType(t, v), client.peer);
}

void ServerApp::dropClient(int index) {
  auto& slot = clients_[static_cast<std::size_t>(index)];
  if (!slot) return;
  poller_.remove(slot->socket.get());
  slot->socket->close();
  client_of_peer_.erase(slot->peer);
  slot.reset();
}

void ServerApp::onPlayerDatagram(int index, std::string_view bytes) {
  Client* c = clients_[static_cast<std::size_t>(index)].get();
  if (!c || bytes.empty()) return;
  if (sim_.serverParam().synch_mode) {
    // Kept until the step and executed there in the cycle's execution order (command_order.h), so
    // that a seeded game does not depend on the order in which datagrams happen to arrive.
    c->pending.emplace_back(bytes);
    if (endsThinkPhase(withoutTerminator(bytes))) c->done = true;
    return;
  }
  executePlayer(index, bytes);
}

void ServerApp::executePlayer(int index, std::string_view bytes) {
  const bool terminated = bytes.find('\0') != std::string_view::npos;
  const std::string_view text = withoutTerminator(bytes);
  const PlayerId id = PlayerId::fromIndex(index);
  if (!terminated && PlayerSerializer::forVersion(sim_.state().player(id).version).warnsUnterminated())
    sendToPlayer(index, "(warning message_not_null_terminated)");
  if (rcl_) rcl_->received(sim_.state().game, playerLabel(id), text);
  const CommandResult r = sim_.executePlayerCommands(id, text);
  for (const std::string& reply : r.replies) sendToPlayer(index, reply);
  Client* c = clients_[static_cast<std::size_t>(index)].get();
  if (r.done && c) c->done = true;
  if (r.sense_body_requested) {
    buffer_.clear();
    buildSenseBody(sim_.state(), sim_.serverParam(), id, buffer_);
    sendToPlayer(index, buffer_.view());
  }
  // The core answers (clang (ver MIN MAX)) with (ok clang (ver MIN MAX)); the versions decide what
  // the player hears of its coach's messages, and its online coach is told them.
  for (const std::string& reply : r.replies) {
    int min = 0, max = 0;
    if (!c || std::sscanf(reply.c_str(), "(ok clang (ver %d %d))", &min, &max) != 2) continue;
    c->clang_min = min;
    c->clang_max = max;
    auto& coach = olcoaches_[static_cast<std::size_t>(sideIndex(id.side))];
    if (coach) sendClangVersions(*coach, sim_.state().player(id), *c);
  }
  if (r.bye) dropClient(index);
  flushEvents();
}

void ServerApp::executePending() {
  // All slots, whoever sent something: the order of a cycle depends on the seed and the cycle only.
  const GameState& g = sim_.state().game;
  for (const int slot : command_order_.forCycle(static_cast<int>(clients_.size()), g.time, g.stoppage)) {
    const auto i = static_cast<std::size_t>(slot);
    if (!clients_[i] || clients_[i]->pending.empty()) continue;
    auto pending = std::move(clients_[i]->pending);
    clients_[i]->pending.clear();
    for (const std::string& d : pending) {
      if (!clients_[i]) break;  // bye
      executePlayer(static_cast<int>(i), d);
    }
  }
}

// ---------------------------------------------------------------- trainer and online coach

void ServerApp::onTrainerPort(const UdpEndpoint& from, std::string_view bytes) {
  const std::string_view text = withoutTerminator(bytes);
  if (text.empty()) return;
  if (trainer_ && from == trainer_->peer) {
    onTrainerDatagram(bytes);
    return;
  }
  if (!startsWith(text, "(init")) {
    trainer_socket_->queue("(error unknown_command)", from);
    return;
  }
  const ServerParam& sp = sim_.serverParam();
  if (!sp.coach && !sp.coach_w_referee) {
    trainer_socket_->queue("(error connected_offline_coach_without_coach_mode)", from);
    return;
  }
  if (trainer_) {
    trainer_socket_->queue("(error already_have_offline_coach)", from);
    return;
  }
  auto t = std::make_unique<Trainer>();
  t->socket = UdpSocket::create();
  if (auto e = t->socket->bind(opt_.host, 0)) {
    trainer_socket_->queue("(error connection_failed)", from);
    return;
  }
  t->peer = from;
  t->socket->connectTo(from);
  t->version = initVersion(text, 19.0);
  poller_.add(t->socket, [this](const UdpEndpoint&, std::string_view b) { onTrainerDatagram(b); });
  trainer_ = std::move(t);
  if (rcl_) rcl_->received(sim_.state().game, "Coach", text);
  trainer_->socket->queue("(init ok)", trainer_->peer);
  sendParameters(*trainer_, trainer_->version);
}

// Executed and answered on arrival in both modes, as rcssserver does (its synch loop parses every
// datagram as it is read): a trainer that waits for (ok ...) or a (look) before the players finish
// their think phase must not stall. Players' commands of the same think phase are only executed at
// its end, so a trainer command always acts before them: the order stays deterministic.
void ServerApp::onTrainerDatagram(std::string_view bytes) {
  if (!trainer_ || bytes.empty()) return;
  executeTrainer(bytes);
}

void ServerApp::executeTrainer(std::string_view bytes) {
  const std::string_view text = withoutTerminator(bytes);
  if (text.empty() || !trainer_) return;
  if (rcl_) rcl_->received(sim_.state().game, "Coach", text);
  const TrainerResult r = sim_.executeTrainerCommand(text);
  if (r.done) trainer_->done = true;
  if (r.eye) trainer_->eye = *r.eye;
  if (r.ear) trainer_->ear = *r.ear;
  // What the command caused (a change_mode's referee message) goes out before its (ok ...), as
  // rcssserver announces the mode change while executing the command and answers afterwards.
  flushEvents();
  for (const std::string& reply : r.replies) trainer_->socket->queue(reply, trainer_->peer);
}

}  // namespace pg::server
