#include "server/core/referee/referees.h"

#include "server/core/referee/ball_stuck_rule.h"
#include "server/core/referee/catch_rule.h"
#include "server/core/referee/foul_rule.h"
#include "server/core/referee/free_kick_rule.h"
#include "server/core/referee/kick_off_position_rule.h"
#include "server/core/referee/offside_rule.h"
#include "server/core/referee/time_rule.h"
#include "server/core/referee/touch_rule.h"
#include "server/core/simulation.h"

namespace pg::server {

std::unique_ptr<Referees> makeReferees(Simulation& sim) {
  auto refs = std::make_unique<Referees>(sim.state());
  // server::coach=1 hands refereeing to the trainer: no automatic rules at all.
  if (sim.serverParam().coach) return refs;
  refs->add(std::make_unique<TimeRule>(sim));
  refs->add(std::make_unique<BallStuckRule>(sim));
  refs->add(std::make_unique<KickOffPositionRule>(sim));
  refs->add(std::make_unique<OffsideRule>(sim));
  refs->add(std::make_unique<FreeKickRule>(sim));
  refs->add(std::make_unique<TouchRule>(sim));
  refs->add(std::make_unique<CatchRule>(sim));
  refs->add(std::make_unique<FoulRule>(sim));
  refs->add(std::make_unique<PenaltyRule>(sim));
  return refs;
}

}  // namespace pg::server
