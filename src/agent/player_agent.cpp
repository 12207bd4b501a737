#include "agent/player_agent.h"

#include <algorithm>
#include <iostream>
#include <sstream>

#include "agent/learned_pass_selector.h"
#include "agent/situation_builder.h"
#include "formations/role.h"
#include "learning/possession_tracker.h"

namespace pg {
namespace {

template <class... F>
struct Overloaded : F... {
  using F::operator()...;
};
template <class... F>
Overloaded(F...) -> Overloaded<F...>;

std::string describe(const Intent& intent, const CommandSet& commands) {
  return std::string(intentName(intent)) + " -> " + commands.toWire();
}

}  // namespace

PlayerAgent::PlayerAgent(PlayerOptions options, FormationSet formations, std::uint64_t seed)
    : options_(std::move(options)),
      formations_(std::move(formations)),
      seed_(seed),
      rng_(seed),
      connection_(options_.host, options_.port, options_.handle_stop_signals),
      wm_(options_.team),
      log_(options_.log_dir, parseLogLevel(options_.log_level).value_or(LogLevel::Off)),
      passes_(std::make_unique<UniformPassSelector>()) {
  execution_.positioning_reserve = options_.stamina_reserve;
  execution_.pass = skills::PassKick{options_.base.pass_end_speed, options_.base.lead_passes};
  execution_.uva_kick = options_.base.uva_kick;
  execution_.uva_look = options_.base.uva_look;
  execution_.uva_intercept = options_.base.uva_intercept;
  if (options_.base.uva_stamina) {
    // UvA's deMeer5 keeps no stamina in reserve; its own thresholds are in the decision.
    execution_.positioning_reserve = 0.0;
    execution_.chase_reserve = 0.0;
  }
  decision_settings_ = decisionSettings();
  wm_.setGoalie(options_.goalie);
  wm_.setGhostRemoval(options_.base.ghost_removal);
}

PlayerAgent::~PlayerAgent() = default;

void PlayerAgent::log(LogLevel level, const std::string& text) { log_.write(level, wm_.cycle(), text); }

int PlayerAgent::run() {
  if (!connect()) return 1;
  last_receive_ = Clock::now();
  const auto silence = std::chrono::duration<double>(options_.server_timeout_s);
  bool server_lost = false;
  while (!game_over_) {
    const auto datagram = connection_.receive(nextTimeout());
    const auto now = Clock::now();
    if (connection_.stopRequested()) {
      log(LogLevel::Info, "stop signal, exiting");
      break;
    }
    if (datagram) {
      last_receive_ = now;
      handleDatagram(*datagram);
    } else if (now - last_receive_ > silence) {
      std::cerr << "player " << wm_.unum() << ": the server stopped answering: no message from the server for "
                << options_.server_timeout_s << " s, exiting\n";
      log(LogLevel::Info, "server silent, exiting");
      server_lost = true;
      break;
    }
    if (see_deadline_ && Clock::now() >= *see_deadline_) {
      see_deadline_.reset();
      if (timing_.onSeeDeadline()) act(false);
    }
  }
  // Leave first, so that a synch-mode server does not wait for us while the learner saves.
  connection_.send("(bye)");
  finishGame();
  return server_lost ? kExitServerLost : 0;
}

bool PlayerAgent::connect() {
  const std::string hello = options_.reconnect_unum > 0 ? reconnectMessage(options_.team, options_.reconnect_unum)
                                                        : initMessage(options_.team, options_.version, options_.goalie);
  const auto wait = std::chrono::duration_cast<std::chrono::milliseconds>(
      std::chrono::duration<double>(options_.init_timeout_s));
  for (int attempt = 0; attempt < options_.init_attempts && !initialised_ && !init_error_ && !connection_.stopRequested();
       ++attempt) {
    connection_.resetPeer();
    connection_.send(hello);
    const auto until = Clock::now() + wait;
    while (!initialised_ && !init_error_ && !connection_.stopRequested() && Clock::now() < until) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(until - Clock::now());
      if (auto datagram = connection_.receive(std::max(left, std::chrono::milliseconds(1))))
        handleDatagram(*datagram);
    }
  }
  if (!initialised_) {
    std::cerr << "player: no " << (init_error_ ? "valid " : "") << "init reply from " << options_.host << ":"
              << options_.port << "\n";
    return false;
  }
  return true;
}

void PlayerAgent::setUpAfterInit() {
  // A team started with one --seed still gets a different random stream per player.
  rng_.seed(seed_ + 7919u * static_cast<std::uint64_t>(wm_.unum()));
  // One line on stderr: start_team.sh waits for it before starting the next player.
  std::cerr << "player: connected as " << sideChar(wm_.side()) << " " << wm_.unum() << std::endl;
  log_.open(options_.team, wm_.unum());
  log(LogLevel::Info, "connected as " + std::string(1, sideChar(wm_.side())) + " " + std::to_string(wm_.unum()) +
                          " (server port " + std::to_string(connection_.peerPort()) + ")");
  if (options_.base.learners_pass && formations_.isLearner(wm_.unum())) {
    try {
      learner_ = std::make_unique<learning::PassLearningAgent>(options_.learning, wm_.unum());
      passes_ = std::make_unique<LearnedPassSelector>(*learner_);
    } catch (const std::exception& e) {
      // A player without its learner still plays (uniform passes); the reason is printed once.
      std::cerr << "player " << wm_.unum() << ": learning disabled: " << e.what() << "\n";
    }
  }
}

void PlayerAgent::handleDatagram(std::string_view datagram) {
  SensorMessage message = parser_.parse(datagram);
  handle(message);
  parser_.recycle(std::move(message));  // the next see reuses its lists
}

void PlayerAgent::handle(const SensorMessage& message) {
  std::visit(Overloaded{
                 [&](const InitReply& init) {
                   InitReply reply = init;
                   if (reply.reconnect) {
                     // (reconnect SIDE MODE) carries no number: it is the one we asked for. Handed
                     // on as a plain init so that the world model takes the number.
                     reply.reconnect = false;
                     reply.unum = options_.reconnect_unum;
                   }
                   wm_.applyInit(reply);
                   wm_.setGoalie(options_.goalie);
                   if (!initialised_) {
                     initialised_ = true;
                     setUpAfterInit();
                   }
                 },
                 [&](const BodySense& body) {
                   wm_.applyBodySense(body);
                   onBodySense(body);
                 },
                 [&](const VisualObservation& see) {
                   wm_.applySee(see);
                   onSee();
                 },
                 [&](const ThinkMessage&) { onThink(); },
                 [&](const ServerReply& reply) {
                   if (reply.kind == ServerReply::Kind::Error) {
                     if (!initialised_) init_error_ = true;
                     std::cerr << "player " << wm_.unum() << ": server error: " << reply.text << "\n";
                   }
                   log(LogLevel::Debug, "server reply: " + reply.text);
                 },
                 [&](const MalformedMessage& bad) { log(LogLevel::Error, "malformed message: " + bad.reason); },
                 [&](const auto& other) { wm_.apply(SensorMessage(other)); },
             },
             message);
  if (initialised_ && wm_.playMode() == PlayMode::TimeOver) game_over_ = true;
}

void PlayerAgent::onBodySense(const BodySense& body) {
  sensed_ = true;
  trackPlayMode();
  if (wm_.serverParam().synch_mode) timing_.setSynchMode(true);
  switch (timing_.onSenseBody(body.view_width)) {
    case ActionTiming::Next::ActNow: act(false); break;
    case ActionTiming::Next::WaitForSee:
      see_deadline_ = Clock::now() + std::chrono::microseconds(static_cast<long>(options_.see_wait_ms * 1000.0));
      break;
    case ActionTiming::Next::WaitForThink: break;
  }
}

void PlayerAgent::onSee() {
  if (timing_.onSee()) {
    see_deadline_.reset();
    act(false);
  }
}

void PlayerAgent::onThink() {
  timing_.onThink();
  see_deadline_.reset();
  if (sensed_ && timing_.pending()) {
    act(true);
  } else {
    connection_.send("(done)");  // nothing new since the last think: just let the server go on
  }
}

void PlayerAgent::trackPlayMode() {
  if (wm_.playMode() != last_mode_) {
    log(LogLevel::Info, "play mode " + std::string(toString(wm_.playMode())));
    last_mode_ = wm_.playMode();
    cycles_in_mode_ = 0;
  } else {
    ++cycles_in_mode_;
  }
}

void PlayerAgent::act(bool with_done) {
  timing_.acted();
  const Situation s =
      situationFrom(wm_, cycles_in_mode_, options_.base.known_player_confidence, options_.base.demeer5,
                    options_.base.ball_known_confidence);
  if (learner_) observePossession(s);
  DecisionContext context{formations_, *passes_, rng_, decision_settings_};
  auto carried = kick_commitment_.carriedOver(timing_.cycleIndex(), s.ball_kickable);
  // UvA's kickTo decides every kick afresh (a shot's corner follows the cycle); a pass learner's pass
  // is still one decision until the ball has left.
  if (carried && execution_.uva_kick && !std::holds_alternative<intent::Pass>(*carried)) carried.reset();
  const Intent intent = carried ? *carried : decide(s, context);
  // A continued plan must finish within the kicks left (re-planned from scratch every cycle, a
  // three-kick plan would only ever make its first, repositioning kick).
  execution_.max_kicks =
      carried ? std::max(1, KickCommitment::kMaxKicks - kick_commitment_.kicksSoFar(timing_.cycleIndex())) : 3;
  kick_commitment_.record(timing_.cycleIndex(), intent);
  CommandSet commands = commandsFor(intent, wm_, execution_, &intercept_memory_);
  // Tell the others of a kick that took place (the goalie must not catch a teammate's: back pass);
  // a kick command the server refused is not one (its counter did not rise).
  if (wm_.kickedLastStep() && !commands.say) commands.say = std::string(kKickSay);
  wm_.recordCommand(commands);
  datagram_.clear();
  commands.appendWire(datagram_);
  if (with_done) datagram_ += "(done)";
  if (!datagram_.empty()) connection_.send(datagram_);
  if (log_.enabled(LogLevel::Debug)) log(LogLevel::Debug, describe(intent, commands));
}

DecisionSettings PlayerAgent::decisionSettings() const {
  DecisionSettings settings;
  settings.set_play_urgency_cycles = options_.set_play_urgency_cycles;
  settings.goalie_catches_teammates_ball = options_.base.goalie_catches_teammates_ball;
  settings.pass_to_goalie = options_.base.pass_to_goalie;
  settings.possession_shift = options_.base.possession_shift;
  settings.max_x_to_ball_when_ours = options_.base.max_x_to_ball_when_ours;
  settings.strategy = options_.base.demeer5 ? BaseStrategy::DeMeer5 : BaseStrategy::PassGrad;
  settings.uva_strategic_position = options_.base.uva_strategic_position;
  settings.learners_pass = options_.base.learners_pass;
  return settings;
}

void PlayerAgent::observePossession(const Situation& s) {
  learning::PossessionObservation obs;
  obs.cycle = s.cycle;
  obs.play_mode = s.mode;
  obs.our_side = s.our_side;
  obs.nearest = learning::nearestToBall(worldViewFrom(s), s.ball_known ? std::optional<Vec2>(s.ball_pos)
                                                                       : std::nullopt);
  obs.ball = s.ball_known ? std::optional<Vec2>(s.ball_pos) : std::nullopt;
  // A waiting reward rule (goal) can settle several episodes in one cycle.
  for (const auto& report : learner_->observe(obs)) {
    if (!log_.enabled(LogLevel::Info)) break;
    std::ostringstream text;
    text << "episode " << report.episode.begin << ".." << report.episode.end << " decisions "
         << report.decisions << " reward " << report.reward << (report.learned ? " learned" : "");
    log(LogLevel::Info, text.str());
  }
}

void PlayerAgent::finishGame() {
  if (learner_) {
    try {
      learner_->endGame(wm_.cycle());
    } catch (const std::exception& e) {
      std::cerr << "player " << wm_.unum() << ": saving the learner failed: " << e.what() << "\n";
    }
  }
  log(LogLevel::Info, "game over, score " + std::to_string(wm_.ourScore()) + ":" + std::to_string(wm_.theirScore()));
}

std::chrono::milliseconds PlayerAgent::nextTimeout() const {
  using std::chrono::milliseconds;
  const auto now = Clock::now();
  auto limit = std::chrono::duration_cast<milliseconds>(
      std::chrono::duration<double>(options_.server_timeout_s) - (now - last_receive_));
  if (see_deadline_) limit = std::min(limit, std::chrono::duration_cast<milliseconds>(*see_deadline_ - now));
  return std::max(limit, milliseconds(1));
}

}  // namespace pg
