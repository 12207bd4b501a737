#pragma once
// Goalie catches (spec 9.6): a legal catch gives a free kick to the goalie's side; a catch (or a
// punch) outside the own penalty area, or leaving the area with the ball, is a catch fault; catching
// a ball last played by a teammate with no opponent touch in between is a back pass (indirect free
// kick for the opponents after 30 cycles).
#include <optional>

#include "server/core/referee/rule.h"

namespace pg::server {

class CatchRule : public RefereeRule {
 public:
  using RefereeRule::RefereeRule;
  void analyse() override;
  void kickTaken(PlayerId kicker, double accel) override;
  void tackleTaken(PlayerId tackler, double accel, bool) override { kickTaken(tackler, accel); }
  void ballTouched(PlayerId player) override;
  void ballCaught(PlayerId goalie) override;
  void ballPunched(PlayerId goalie) override;
  void playModeChange(PlayMode mode) override;

 private:
  void markTouch(Side side);
  void callBackPass(Side goalie_side);
  void callCatchFault(Side side);
  bool analyseOffence(PlayMode pm);
  bool outsideOwnArea(Side side) const;
  bool isBackPass(PlayerId goalie, bool require_earlier_cycle) const;

  bool team_touched_[2] = {false, false};
  std::optional<PlayerId> last_back_passer_;
  std::optional<PlayerId> before_last_back_passer_;
  int last_back_passer_time_ = -1;
  int after_back_pass_time_ = 0;
  int after_catch_fault_time_ = 0;
};

}  // namespace pg::server
