#pragma once
// Half time, extra time and the end of the game (spec 9.1): at half_time cycles `half_time` and a
// new before_kick_off; at half_time*nr_normal_halfs `time_up` unless the game is drawn and extra
// halves are configured (`time_extended`). A draw at the end with penalty_shoot_outs on is left to
// the PenaltyRule (the clock keeps running through the shoot-out).
#include "server/core/referee/rule.h"

namespace pg::server {

class TimeRule : public RefereeRule {
 public:
  using RefereeRule::RefereeRule;
  bool activeInPenaltyShootOut() const override { return true; }
  void analyse() override;

 private:
  void endGame(const char* message);
  int half_time_count_ = 0;  // halves completed so far
};

}  // namespace pg::server
