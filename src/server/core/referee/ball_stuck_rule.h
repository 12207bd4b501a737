#pragma once
// Ball stuck (spec 9.4): in play_on, a ball that stays within ball_stuck_area of where it was for
// drop_ball_time cycles is dropped there.
#include "common/geom/vector2.h"
#include "server/core/referee/rule.h"

namespace pg::server {

class BallStuckRule : public RefereeRule {
 public:
  using RefereeRule::RefereeRule;
  void analyse() override;

 private:
  Vec2 last_ball_pos_{0.0, 0.0};
  int counter_ = 0;
};

}  // namespace pg::server
