#pragma once
// Interface of one automatic referee rule. The Simulation forwards every ball event to every rule
// (in a fixed order) and calls analyse() once per step; a rule changes the game only through the
// Simulation (play mode, ball placement, player placement), so rules stay independent of each other.
#include "common/protocol/play_mode.h"
#include "server/core/world_state.h"

namespace pg::server {

class Simulation;

class RefereeRule {
 public:
  explicit RefereeRule(Simulation& sim) : sim_(sim) {}
  virtual ~RefereeRule() = default;
  RefereeRule(const RefereeRule&) = delete;
  RefereeRule& operator=(const RefereeRule&) = delete;

  // During a penalty shoot-out only the rules that say so are consulted (rcssserver's other
  // referees return at once in the penalty modes); play-mode changes still reach every rule.
  virtual bool activeInPenaltyShootOut() const { return false; }
  virtual void analyse() {}
  virtual void kickTaken(PlayerId /*kicker*/, double /*accel*/) {}
  virtual void failedKickTaken(PlayerId /*kicker*/) {}
  virtual void tackleTaken(PlayerId /*tackler*/, double /*accel*/, bool /*foul*/) {}
  virtual void failedTackleTaken(PlayerId /*tackler*/, bool /*foul*/) {}
  virtual void ballTouched(PlayerId /*player*/) {}
  virtual void ballCaught(PlayerId /*goalie*/) {}
  virtual void ballPunched(PlayerId /*goalie*/) {}
  virtual void playModeChange(PlayMode /*mode*/) {}

 protected:
  Simulation& sim_;
};

}  // namespace pg::server
