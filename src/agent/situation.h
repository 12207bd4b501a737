#pragma once
// What the decision needs to know about the game, copied out of the world model once per cycle.
// A plain value, so that decision tests can build any game state by hand. Own frame throughout.
#include <optional>
#include <vector>

#include "common/geom/side.h"
#include "common/geom/vector2.h"
#include "common/protocol/play_mode.h"

namespace pg {

struct KnownPlayer {
  int unum = 0;               // 0 when the number is not known
  Vec2 pos = Vec2::Zero();
  int last_seen_cycle = 0;
  bool goalie = false;
  // -1: unknown, not within the horizon, or not computed: situationFrom estimates teammates' intercepts
  // only where the decision compares them (play on or drop ball, ball known and not kickable by self),
  // and only up to one cycle short of self_intercept_cycles when that is known (a slower teammate
  // does not change the choice).
  int intercept_cycles = -1;
};

struct Situation {
  int cycle = 0;
  PlayMode mode = PlayMode::BeforeKickOff;
  Side our_side = Side::Left;
  int cycles_in_mode = 0;     // cycles since the current play mode began

  int self_unum = 0;
  bool self_goalie = false;
  Vec2 self_pos = Vec2::Zero();
  double stamina = 8000.0;
  double recovery = 1.0;

  bool ball_known = true;     // the ball's position is recent enough to act on
  Vec2 ball_pos = Vec2::Zero();
  Vec2 ball_vel = Vec2::Zero();
  bool ball_kickable = false;
  bool ball_catchable = false;
  // The ball was last touched by one of us (self included): a goalie catch would be a back pass.
  bool ball_last_touched_by_us = false;
  int self_intercept_cycles = -1;         // -1: not within the prediction horizon
  Vec2 self_intercept_pos = Vec2::Zero(); // where we would reach the ball (when the cycles are known)
  // UvA's ball races (situationFrom with uva_races): the fewest cycles a known opponent needs to the
  // ball, looked for no further than our team's best; -1: none that fast, or not computed.
  int fastest_opponent_cycles = -1;

  std::vector<KnownPlayer> teammates;  // self excluded
  std::vector<KnownPlayer> opponents;

  bool ourSetPlay() const { return isSetPlayFor(mode, our_side); }
  bool theirSetPlay() const { return isSetPlayFor(mode, opposite(our_side)); }
  // Modes in which (move) works for every player.
  bool moveAllowed() const {
    return mode == PlayMode::BeforeKickOff || mode == PlayMode::GoalLeft || mode == PlayMode::GoalRight;
  }
  bool ourKickOff() const { return mode == withSide(PlayMode::KickOffLeft, our_side); }
  bool ourFreeKick() const { return mode == withSide(PlayMode::FreeKickLeft, our_side); }
};

}  // namespace pg
