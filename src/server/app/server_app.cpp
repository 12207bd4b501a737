#include "server/app/server_app.h"

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <ostream>

#include "common/params/param_io.h"
#include "server/sensors/body_sensor.h"
#include "server/sensors/coach_serializer.h"
#include "server/sensors/coach_visual.h"
#include "server/sensors/player_serializer.h"

namespace pg::server {
namespace {

std::uint64_t clockSeed() {
  return static_cast<std::uint64_t>(std::chrono::system_clock::now().time_since_epoch().count());
}

}  // namespace

ServerApp::ServerApp(ServerOptions options, std::ostream& out, std::ostream& err)
    : opt_(std::move(options)),
      out_(out),
      err_(err),
      seed_(opt_.seed.value_or(clockSeed())),
      signals_(io_, SIGINT, SIGTERM),
      sim_(opt_.sp, opt_.pp, seed_, true),
      visual_(sim_.serverParam(), sim_.playerTypes()),
      aural_(sim_.serverParam()),
      auto_mode_(sim_.serverParam()),
      sensor_rng_(seed_ ^ 0x9E3779B97F4A7C15ULL),
      see_places_(seed_),
      // Its own stream, so that the order's draws leave the simulation's and the sensors' alone.
      command_order_(opt_.command_order, seed_ ^ 0xC2B2AE3D27D4EB4FULL),
      start_time_(std::time(nullptr)),
      freeform_budgets_{FreeformBudget::fromParams(sim_.serverParam()), FreeformBudget::fromParams(sim_.serverParam())} {
  sim_.setCatchRules(opt_.catch_rules);
}

ServerApp::~ServerApp() = default;

std::optional<std::string> ServerApp::start() {
  const ServerParam& sp = sim_.serverParam();
  init_socket_ = UdpSocket::create();
  trainer_socket_ = UdpSocket::create();
  olcoach_socket_ = UdpSocket::create();
  if (auto e = init_socket_->bind(opt_.host, sp.port)) return e;
  if (auto e = trainer_socket_->bind(opt_.host, sp.coach_port)) return e;
  if (auto e = olcoach_socket_->bind(opt_.host, sp.olcoach_port)) return e;
  player_port_ = init_socket_->localPort();
  trainer_port_ = trainer_socket_->localPort();
  olcoach_port_ = olcoach_socket_->localPort();
  poller_.add(init_socket_, [this](const UdpEndpoint& from, std::string_view b) { onInitPort(from, b); });
  poller_.add(trainer_socket_, [this](const UdpEndpoint& from, std::string_view b) { onTrainerPort(from, b); });
  poller_.add(olcoach_socket_, [this](const UdpEndpoint& from, std::string_view b) { onOnlineCoachPort(from, b); });
  if (sp.game_logging) {
    rcg_ = std::make_unique<RcgWriter>(sim_.serverParam(), start_time_);
    if (auto e = rcg_->open(sim_.playerParam(), sim_.playerTypes())) return e;
  }
  if (sp.text_logging) {
    rcl_ = std::make_unique<RclWriter>(sim_.serverParam(), start_time_);
    if (auto e = rcl_->open()) return e;
  }
  signals_.async_wait([this](const boost::system::error_code& ec, int) {
    if (!ec) stop_requested_ = true;
  });
  out_ << "soccer_server: players on " << opt_.host << ':' << player_port_ << ", trainer on " << trainer_port_
       << ", online coaches on " << olcoach_port_ << (sp.synch_mode ? " (synch mode)" : " (real time)") << '\n'
       << "Simulator Random Seed: " << seed_ << '\n'
       << "Hetero Player Seed: " << sim_.playerParam().random_seed << std::endl;
  return std::nullopt;
}

int ServerApp::run() {
  if (sim_.serverParam().synch_mode) timer_ = std::make_unique<SynchTimer>();
  else timer_ = std::make_unique<RealTimeTimer>(std::chrono::milliseconds(sim_.serverParam().simulator_step));
  timer_->run(*this);
  finish();
  return consecutive_missed_ > 20 ? 2 : 0;
}

void ServerApp::requestStop() {
  stop_requested_ = true;
  poller_.wake();
}

// ---------------------------------------------------------------- cycle phases

namespace {
double secondsSince(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }
}  // namespace

void ServerApp::poll(Clock::time_point deadline, bool stop_when_all_done) {
  const auto begin = Clock::now();
  struct Account {
    double& total;
    Clock::time_point from;
    ~Account() { total += secondsSince(from); }
  } account{profile_.wait_s, begin};
  deliverSignals();
  while (!finished_) {
    if (stop_requested_) {
      finished_ = true;
      return;
    }
    if (stop_when_all_done && allDone()) return;
    if (Clock::now() >= deadline) return;
    // Spinning before sleeping was measured to cost more CPU than it saves wake-ups (2 cores).
    if (poller_.waitAndDispatch(deadline, std::chrono::milliseconds(50)) == 0) deliverSignals();
    flushAll();
  }
}

// Runs ready Asio handlers without blocking: this is how the signal_set's SIGINT/SIGTERM arrive.
// At most every few milliseconds: each run is a system call, and a synch cycle takes well under one.
void ServerApp::deliverSignals() {
  const auto now = Clock::now();
  if (now - signals_polled_ < std::chrono::milliseconds(5)) return;
  signals_polled_ = now;
  io_.poll();
  if (io_.stopped()) io_.restart();
}

void ServerApp::flushAll() {
  init_socket_->flush();
  trainer_socket_->flush();
  olcoach_socket_->flush();
  for (auto& c : clients_)
    if (c) c->socket->flush();
  if (trainer_) trainer_->socket->flush();
  for (auto& c : olcoaches_)
    if (c) c->socket->flush();
}

void ServerApp::beginThink() {
  // After a step the players' (think) already went out with their sensors (sendSensors); only the
  // very first think phase, before any step, is started here.
  if (!thinks_sent_) {
    for (std::size_t i = 0; i < clients_.size(); ++i) {
      Client* c = clients_[i].get();
      if (!c) continue;
      const PlayerState& p = sim_.state().players[i];
      c->done = false;
      c->waited = p.enabled && p.connected;
      if (c->waited) c->socket->queue("(think)", c->peer);
    }
  }
  thinks_sent_ = false;
  if (trainer_) {
    trainer_->done = false;
    trainer_->waited = trainer_->eye;
    if (trainer_->waited) trainer_->socket->queue("(think)", trainer_->peer);
  }
  // rcssserver also waits for each online coach whose eye is on. A coach whose process has gone
  // without a bye (its port unreachable, as the UvA coach at time_over) is let go: rcssserver waits
  // for it every cycle, and crashes forwarding the players' says to it.
  for (auto& c : olcoaches_) {
    if (c && c->socket->peerRefused()) {
      err_ << "soccer_server: the online coach (" << sideChar(c->side) << ") is gone (port unreachable)\n";
      poller_.remove(c->socket.get());
      c->socket->close();
      c.reset();
    }
    if (!c) continue;
    c->done = false;
    c->waited = c->eye;
    if (c->waited) c->socket->queue("(think)", c->peer);
  }
  flushAll();
}

bool ServerApp::allDone() const {
  for (std::size_t i = 0; i < clients_.size(); ++i) {
    const Client* c = clients_[i].get();
    if (c && c->waited && !c->done && sim_.state().players[i].enabled) return false;
  }
  for (const auto& c : olcoaches_)
    if (c && c->waited && !c->done && !c->socket->peerRefused()) return false;
  return !(trainer_ && trainer_->waited && !trainer_->done);
}

void ServerApp::missedCycle() {
  ++consecutive_missed_;
  err_ << "Someone missed a cycle (time " << sim_.state().game.time << ")\n";
  if (consecutive_missed_ > 20) {
    err_ << "soccer_server: more than 20 consecutive cycles missed, shutting down" << std::endl;
    finished_ = true;
  }
}

bool ServerApp::holdingForTeams() const {
  const ServerParam& sp = sim_.serverParam();
  const GameState& g = sim_.state().game;
  return sp.synch_mode && sp.auto_mode && g.time <= 0 && g.play_mode == PlayMode::BeforeKickOff &&
         !sim_.allPlayersConnected();
}

Clock::duration ServerApp::minimumThinkTime() const {
  const GameState& g = sim_.state().game;
  if (g.time <= 0 && g.play_mode == PlayMode::BeforeKickOff && !sim_.allPlayersConnected())
    return std::chrono::milliseconds(opt_.pregame_pause_ms);
  return Clock::duration::zero();
}

void ServerApp::step() {
  // Also here: with nobody to wait for (no players, or all done at once) a synch cycle never polls.
  deliverSignals();
  if (stop_requested_) {
    finished_ = true;
    return;
  }
  auto t0 = Clock::now();
  if (sim_.serverParam().synch_mode) {
    if (allDone()) consecutive_missed_ = 0;
    executePending();
  }
  profile_.execute_s += secondsSince(t0);
  if (holdingForTeams()) {
    // Nothing is simulated or sensed until both teams are in: every player then meets the same
    // pre-game cycles, so a seeded game repeats whatever the connection timing (without this, the
    // early players' noisy turns drew from the noise generator a timing-dependent number of times).
    if (auto_mode_.afterStep(sim_.state().game.play_mode, sim_.state().game.time, false) == AutoMode::Action::KickOff)
      sim_.startKickOff();  // connect_wait ran out with players missing: play with who is there
    sendCoachLanguage();
    flushEvents();
    return;
  }
  t0 = Clock::now();
  // The visual tick between the think phase's end and the step (clients without synch see).
  sendVisualTicks(VisualTicks::kBeforeStep);
  sendCoachLanguage();
  sim_.step();
  awardFreeformMessages();
  if (rcg_) rcg_->recordStep(sim_.state());
  const GameState& g = sim_.state().game;
  switch (auto_mode_.afterStep(g.play_mode, g.time, sim_.allPlayersConnected())) {
    case AutoMode::Action::KickOff: sim_.startKickOff(); break;
    case AutoMode::Action::EndGame: finished_ = true; break;
    case AutoMode::Action::None: break;
  }
  flushEvents();
  profile_.step_s += secondsSince(t0);
  t0 = Clock::now();
  sendSensors();
  // Every client's messages go out in one burst after all are built (one sendmmsg per client),
  // instead of each client's as soon as it is built: the receivers are then woken once and stay
  // busy, rather than being woken (a cross-core interrupt on a VM) by each client's messages.
  // Measured: about 60 us less server CPU per cycle with 22 clients.
  const auto sent_from = Clock::now();
  flushAll();
  profile_.send_s += secondsSince(sent_from);
  profile_.sensors_s += secondsSince(t0);
  ++profile_.cycles;
}

void ServerApp::sendSensors() {
  const WorldState& world = sim_.state();
  const ServerParam& sp = sim_.serverParam();
  for (std::size_t i = 0; i < clients_.size(); ++i) {
    Client* c = clients_[i].get();
    const PlayerState& p = world.players[i];
    if (!c || !p.enabled || !p.connected) continue;
    buffer_.clear();
    buildSenseBody(world, sp, p.id, buffer_);
    c->socket->queue(buffer_.view(), c->peer);
    if (p.id.side == Side::Left ? sp.fullstate_l : sp.fullstate_r) {
      buffer_.clear();
      buildFullstate(world, sp, p.id, buffer_);
      c->socket->queue(buffer_.view(), c->peer);
    }
  }
  aural_.deliver(world, sensor_rng_, [this](PlayerId id, std::string_view text) { sendToPlayer(id.index(), text); });
  if (window_phase_ >= 0) {
    sendVisualTicks(VisualTicks::afterStep(window_phase_));
    window_phase_ = (window_phase_ + 1) % 3;
  }
  const bool synch = sp.synch_mode;
  for (std::size_t i = 0; i < clients_.size(); ++i) {
    Client* c = clients_[i].get();
    if (!c) continue;
    const PlayerState& p = world.players[i];
    const bool active = p.enabled && p.connected;
    if (active && p.synch_see && ++c->visual_count >= synchSeeInterval(p.view_width)) {
      c->visual_count = 0;
      buffer_.clear();
      visual_.build(world, p.id, sensor_rng_, buffer_);
      c->socket->queue(buffer_.view(), c->peer);
    }
    if (synch) {
      // The think is queued behind this client's sensors; all go out after the last message is
      // built (see step()).
      c->done = false;
      c->waited = active;
      if (active) c->socket->queue("(think)", c->peer);
    }
  }
  thinks_sent_ = synch;
  if (trainer_ && trainer_->eye) {
    buffer_.clear();
    buildSeeGlobal(world, sp, buffer_, trainer_->version);
    trainer_->socket->queue(buffer_.view(), trainer_->peer);
  }
  sendOnlineCoachVisuals();
}

// rcssserver's visual ticks for clients without synch see (player_serializer.h, VisualTicks): a see
// on every visual_send_interval-th tick since the client connected or last saw (where a client
// connected during the pre-game hold starts counting: see_places.h).
void ServerApp::sendVisualTicks(int ticks) {
  if (window_phase_ < 0) return;
  const WorldState& world = sim_.state();
  for (int tick = 0; tick < ticks; ++tick) {
    for (std::size_t i = 0; i < clients_.size(); ++i) {
      Client* c = clients_[i].get();
      const PlayerState& p = world.players[i];
      if (!c || !p.enabled || !p.connected || p.synch_see) continue;
      if (++c->visual_count < visualSendInterval(p.view_width, p.view_high)) continue;
      c->visual_count = 0;
      buffer_.clear();
      visual_.build(world, p.id, sensor_rng_, buffer_);
      c->socket->queue(buffer_.view(), c->peer);
    }
  }
}

void ServerApp::flushEvents() {
  SimEvents ev = sim_.takeEvents();
  if (ev.empty()) return;
  const GameState& g = sim_.state().game;
  for (std::size_t k = 0; k < ev.referee.size(); ++k) {
    buffer_.clear();
    buildRefereeHear(k < ev.referee_times.size() ? ev.referee_times[k] : g.time, ev.referee[k], buffer_);
    for (std::size_t i = 0; i < clients_.size(); ++i)
      if (clients_[i] && sim_.state().players[i].enabled) clients_[i]->socket->queue(buffer_.view(), clients_[i]->peer);
    sendToOnlineCoaches(buffer_.view());
    if (trainer_ && trainer_->ear) {
      // rcssserver's trainer grammar puts the sender before the time: (hear referee TIME MSG).
      buffer_.clear();
      buffer_.put("(hear referee ").putInt(k < ev.referee_times.size() ? ev.referee_times[k] : g.time).put(' ');
      buffer_.put(ev.referee[k]).put(')');
      trainer_->socket->queue(buffer_.view(), trainer_->peer);
    }
    if (rcl_) rcl_->referee(g, ev.referee[k]);
  }
  for (const PlayerTypeChange& change : ev.type_changes) {
    for (std::size_t i = 0; i < clients_.size(); ++i) {
      if (!clients_[i] || !sim_.state().players[i].enabled) continue;
      buffer_.clear();
      buffer_.put("(change_player_type ").putInt(change.player.unum);
      if (PlayerId::fromIndex(static_cast<int>(i)).side == change.player.side) buffer_.spaceInt(change.type);
      buffer_.put(')');
      clients_[i]->socket->queue(buffer_.view(), clients_[i]->peer);
    }
    // The online coaches from v7 on: their own team's with the type, the other's without.
    for (auto& c : olcoaches_) {
      if (!c || !OnlineCoachSerializer::forVersion(c->version).getsTypeChanges()) continue;
      buffer_.clear();
      buffer_.put("(change_player_type ").putInt(change.player.unum);
      if (c->side == change.player.side) buffer_.spaceInt(change.type);
      buffer_.put(')');
      c->socket->queue(buffer_.view(), c->peer);
    }
    if (rcl_) rcl_->typeChange(g, change.player, change.type);
  }
  if (!ev.says.empty()) {
    aural_.deliverAtOnce(sim_.state(), ev.says, [this](PlayerId id, std::string_view text) { sendToPlayer(id.index(), text); });
    aural_.queue(ev.says);
    sendSaysToCoaches(ev.says);
  }
}

// rcssserver lets the trainer (with its ear on) and every online coach hear each player's say at
// once, whatever the distance, as (hear TIME (p "TEAM" UNUM[ goalie]) "MSG") (an online coach
// before v7: (hear TIME (player TEAM UNUM) MSG)).
void ServerApp::sendSaysToCoaches(const std::vector<SayMessage>& says) {
  for (const SayMessage& say : says) {
    if (trainer_ && trainer_->ear) {
      buffer_.clear();
      buildCoachHearOfSay(sim_.state(), sim_.serverParam(), say, buffer_);
      trainer_->socket->queue(buffer_.view(), trainer_->peer);
    }
    for (auto& c : olcoaches_) {
      if (!c) continue;
      buffer_.clear();
      OnlineCoachSerializer::forVersion(c->version).hearOfSay(sim_.state(), sim_.serverParam(), say, c->side, buffer_);
      c->socket->queue(buffer_.view(), c->peer);
    }
  }
}

void ServerApp::sendToPlayer(int index, std::string_view text) {
  Client* c = clients_[static_cast<std::size_t>(index)].get();
  if (c) c->socket->queue(text, c->peer);
}

void ServerApp::finish() {
  if (finalized_) return;
  finalized_ = true;
  const GameState& g = sim_.state().game;
  if (rcg_) {
    final_rcg_ = rcg_->finish(sim_.state());
    // What a reader of the game log would take from its end (the cycle of the last show, the final
    // team record), so that the experiment runner need not decompress 20 MB to learn the score.
    buffer_.clear();
    buffer_.put("FINAL ").putInt(rcg_->lastShowCycle()).put(' ');
    formatTeamRecord(g, buffer_);
    out_ << buffer_.view() << '\n';
  }
  if (rcl_) final_rcl_ = rcl_->finish(g);
  const auto name = [&](int s) {
    const std::string& n = g.team_names[static_cast<std::size_t>(s)];
    return n.empty() ? std::string("null") : n;
  };
  out_ << "RESULT " << name(0) << ' ' << g.score[0] << ' ' << g.score[1] << ' ' << name(1) << std::endl;
}

std::string ServerApp::playerLabel(PlayerId id) const {
  return sim_.state().game.team_names[static_cast<std::size_t>(sideIndex(id.side))] + "_" + std::to_string(id.unum);
}

}  // namespace pg::server
