#pragma once
// A pass, shot or clearance may need up to three kicks in consecutive cycles (the kick planner's
// plan). While such a plan runs and the ball stays kickable, the player keeps the same intent
// instead of deciding afresh, so that a half-executed pass is not turned into another action and
// the learner sees one decision per pass.
#include <optional>

#include "agent/intent.h"

namespace pg {

class KickCommitment {
 public:
  static constexpr int kMaxKicks = 3;

  // The intent to keep this cycle, if a plan is running: the previous cycle kicked with it, the ball
  // is still kickable and fewer than kMaxKicks kicks were made.
  std::optional<Intent> carriedOver(long cycle_index, bool ball_kickable) const;
  // Kicks already made by the plan that carriedOver() continues in `cycle_index` (0 for a new one): the
  // plan of the next kick must end within the kicks left, or it would reposition the ball for ever.
  int kicksSoFar(long cycle_index) const { return intent_ && cycle_index == cycle_index_ + 1 ? kicks_ : 0; }
  // Records the intent acted on in `cycle_index`.
  void record(long cycle_index, const Intent& intent);

 private:
  std::optional<Intent> intent_;
  long cycle_index_ = -10;
  int kicks_ = 0;
};

}  // namespace pg
