#pragma once
// One live scenario run: server + scenario player (+ optional other clients), the trainer places the
// player and the ball once the player has connected, switches to play_on and collects the truth for
// a number of cycles. Afterwards the estimates and the truth are joined by cycle.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "live_support.h"

namespace pg::live {

struct Placement {
  Vec2 self = Vec2::Zero();  // global
  double body = 0.0;         // global, degrees
  Vec2 ball = Vec2::Zero();
  Vec2 ball_vel = Vec2::Zero();
};

// A scenario player of our own team ("Live" 2), started after ours and placed with it.
struct TeammateSpec {
  std::string scenario;
  std::vector<std::string> args;
  Vec2 position = Vec2::Zero();  // global
  double body = 0.0;
};

struct ScenarioSpec {
  std::string scenario;               // scenario_player --scenario
  bool real_player = false;           // run build/bin/player (its own decisions) instead
  std::vector<std::string> args;      // more scenario_player arguments
  Placement placement;
  int cycles = 60;                    // play_on cycles to record
  bool synch = true;
  bool right_side = false;            // connect a standing "Other" player first, so ours plays right
  std::vector<std::string> server_args;
  // More ball placements (global, at rest), one every `ball_period` cycles after the start.
  std::vector<Vec2> later_balls;
  int ball_period = 10;
  std::optional<TeammateSpec> teammate;
};

struct ScenarioResult {
  bool completed = false;             // the trainer saw all cycles in time
  Side side = Side::Left;
  int start_time = 0;                 // first play_on cycle
  std::vector<TruthFrame> frames;     // play_on frames, one per cycle
  std::vector<EstimateRow> rows;      // the player's rows in play_on
  std::vector<std::pair<int, std::string>> referee;
  std::vector<int> ball_moved_at;     // first cycle after each of the later ball placements
  ServerParam sp;
  PlayerType type;                    // our player's type
  std::vector<std::string> rcl_lines;   // the server's .rcl, line by line
  std::string diagnostics;            // stderr of the processes, for failure messages

  const TruthFrame* frameAt(int time) const;
  const EstimateRow* rowAt(int cycle) const;
  const TruthPlayer* self(const TruthFrame& f) const { return f.find("Live", 1); }
};

ScenarioResult runScenario(const ScenarioSpec& spec);

std::string vecText(const Vec2& v);

}  // namespace pg::live
