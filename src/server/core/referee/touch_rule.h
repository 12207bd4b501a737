#pragma once
// Ball out of play and goals (spec 9.3): goal when the ball crosses the goal line between the posts
// (not straight from an indirect free kick, not while the defending goalie holds it); otherwise a
// corner kick, goal kick or kick-in by who touched the ball last; after a goal the conceding side
// kicks off 50 stoppage cycles later.
#include <optional>

#include "common/geom/vector2.h"
#include "server/core/referee/rule.h"

namespace pg::server {

class TouchRule : public RefereeRule {
 public:
  using RefereeRule::RefereeRule;
  void analyse() override;
  void kickTaken(PlayerId kicker, double accel) override { touched(kicker, accel); }
  void tackleTaken(PlayerId tackler, double accel, bool) override { touched(tackler, accel); }
  void ballTouched(PlayerId player) override { touched(player, 0.0); }
  void playModeChange(PlayMode mode) override;

 private:
  void analyseImpl();
  void touched(PlayerId player, double accel);
  bool checkGoal();
  bool crossesGoalLine(Side goal_side) const;  // into the goal of `goal_side`

  std::optional<PlayerId> last_touched_;
  int last_touched_time_ = -1;
  double last_touched_accel_ = 0.0;
  std::optional<PlayerId> last_indirect_kicker_;
  bool indirect_mode_ = false;
  int after_goal_time_ = 0;
  Vec2 prev_ball_pos_{0.0, 0.0};
};

}  // namespace pg::server
