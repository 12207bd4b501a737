#pragma once
// Fouls and cards (spec 9.7), checked after every successful tackle against each opponent who can
// kick the ball. A detected foul gives foul_charge_S (S = tackler) with the ball at the tackler's
// position; after 30 cycles a free kick (indirect inside the tackler's penalty area) for the other side.
#include "server/core/referee/rule.h"

namespace pg::server {

class FoulRule : public RefereeRule {
 public:
  using RefereeRule::RefereeRule;
  void analyse() override;
  void tackleTaken(PlayerId tackler, double accel, bool foul) override;
  void playModeChange(PlayMode mode) override;

 private:
  struct Verdict {
    bool charge = false, yellow = false, red = false;
  };
  Verdict checkFoul(PlayerId tackler, bool intentional);
  void callFoul(PlayerId tackler);
  void giveCard(PlayerId tackler, bool red);
  int after_foul_time_ = 0;
};

}  // namespace pg::server
