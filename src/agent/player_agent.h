#pragma once
// The player program: connects, then runs the sense-think-act loop until the game is over or the
// server goes quiet. One decision per cycle (see ActionTiming), at most one body command per cycle
// plus turn_neck / change_view / say, sent in one datagram (with "(done)" in synch mode).
#include <chrono>
#include <memory>
#include <optional>
#include <random>
#include <string>

#include "agent/action_executor.h"
#include "agent/action_timing.h"
#include "agent/debug_log.h"
#include "agent/decision.h"
#include "agent/kick_commitment.h"
#include "agent/pass_selector.h"
#include "agent/player_options.h"
#include "agent/server_connection.h"
#include "formations/formation.h"
#include "learning/pass_learning_agent.h"
#include "worldmodel/sensor_parser.h"
#include "worldmodel/world_model.h"

namespace pg {

class PlayerAgent {
 public:
  PlayerAgent(PlayerOptions options, FormationSet formations, std::uint64_t seed);
  ~PlayerAgent();

  // Exit code after the server went quiet mid-game (the weights are saved, but the game did not end).
  static constexpr int kExitServerLost = 3;
  // Returns the process exit code: 0 after time_over or a stop signal, kExitServerLost after a quiet
  // server, 1 when the connection failed.
  int run();

 private:
  using Clock = std::chrono::steady_clock;

  bool connect();
  void setUpAfterInit();
  void handleDatagram(std::string_view datagram);
  void handle(const SensorMessage& message);
  void onBodySense(const BodySense& body);
  void onSee();
  void onThink();
  void act(bool with_done);
  void trackPlayMode();
  DecisionSettings decisionSettings() const;
  void observePossession(const Situation& s);
  void finishGame();
  std::chrono::milliseconds nextTimeout() const;
  void log(LogLevel level, const std::string& text);

  PlayerOptions options_;
  FormationSet formations_;
  std::uint64_t seed_;
  std::mt19937_64 rng_;
  ServerConnection connection_;
  SensorParser parser_;
  WorldModel wm_;
  ActionTiming timing_;
  DebugLog log_;
  ExecutionSettings execution_;
  DecisionSettings decision_settings_;  // from the options, once
  KickCommitment kick_commitment_;
  skills::UvaInterceptMemory intercept_memory_;  // UvA's intercept: its last interception point
  std::unique_ptr<learning::PassLearningAgent> learner_;  // midfielders only
  std::unique_ptr<PassSelector> passes_;

  bool initialised_ = false;
  bool init_error_ = false;
  bool game_over_ = false;
  bool sensed_ = false;               // at least one sense_body arrived
  Clock::time_point last_receive_;
  std::optional<Clock::time_point> see_deadline_;
  std::string datagram_;  // the commands of the cycle, reused
  PlayMode last_mode_ = PlayMode::Unknown;
  int cycles_in_mode_ = 0;
};

}  // namespace pg
