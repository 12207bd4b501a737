#pragma once
// Set plays (spec 9.4): the restart becomes play_on when the ball is kicked or moves (goal kicks:
// when it leaves the penalty area); opponents are cleared from the ball; a set play not taken within
// drop_ball_time cycles becomes a drop ball; a kick-taker who dashes and plays the ball again before
// anyone else is called for free_kick_fault (30 stoppage cycles, then a free kick for the others).
#include <optional>

#include "server/core/referee/rule.h"

namespace pg::server {

class FreeKickRule : public RefereeRule {
 public:
  using RefereeRule::RefereeRule;
  void analyse() override;
  void kickTaken(PlayerId kicker, double accel) override;
  void tackleTaken(PlayerId tackler, double accel, bool) override { kickTaken(tackler, accel); }
  void ballTouched(PlayerId player) override;
  void playModeChange(PlayMode mode) override;

 private:
  void callFreeKickFault(Side offender);
  bool kickTakerDashedSince() const;
  void placePlayersForGoalKick();
  void analyseFault(Side offender);

  bool kick_taken_ = false;
  std::optional<PlayerId> kick_taker_;
  int kick_taker_dashes_ = 0;
  int timer_ = -1;
  int goal_kick_count_ = 0;
  int after_fault_time_ = 0;
};

}  // namespace pg::server
