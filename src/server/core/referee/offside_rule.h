#pragma once
// Offside (spec 9.5). When a player kicks, tackles or touches the ball, teammates beyond the
// offside line (second-last opponent, never behind the halfway line, or the ball if further) are
// marked; a marked player touching the ball next, or trying a kick/tackle within
// offside_active_area_size of it, is offside. After 30 stoppage cycles the other side gets a free
// kick on the offside line.
#include <optional>
#include <vector>

#include "common/geom/vector2.h"
#include "server/core/referee/rule.h"

namespace pg::server {

class OffsideRule : public RefereeRule {
 public:
  using RefereeRule::RefereeRule;
  void analyse() override;
  void kickTaken(PlayerId kicker, double accel) override { setOffsideMark(kicker, accel); }
  void failedKickTaken(PlayerId kicker) override { checkIntentionalAction(kicker); }
  void tackleTaken(PlayerId tackler, double accel, bool) override { setOffsideMark(tackler, accel); }
  void failedTackleTaken(PlayerId tackler, bool) override { checkIntentionalAction(tackler); }
  void ballTouched(PlayerId player) override { setOffsideMark(player, 0.0); }
  void playModeChange(PlayMode mode) override;

 private:
  struct Candidate {
    PlayerId player;
    Vec2 pos;  // (offside line x, player y): where the free kick is taken
  };
  void setOffsideMark(PlayerId kicker, double accel);
  void checkIntentionalAction(PlayerId kicker);
  void callOffside();
  void keepOffendersAway();

  std::vector<Candidate> candidates_;
  Vec2 offside_pos_{0.0, 0.0};
  int last_kick_time_ = -1;
  int last_kick_stoppage_ = -1;
  double last_kick_accel_ = 0.0;
  std::optional<Side> last_kicker_side_;
  int after_offside_time_ = 0;
};

}  // namespace pg::server
