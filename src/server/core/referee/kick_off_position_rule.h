#pragma once
// Kick-off positioning (spec 9.2): every cycle in before_kick_off and kick_off_*, players are kept
// in their own half and the side not kicking off out of the centre circle. Active with use_offside
// and forbid_kick_off_offside (both on by default), as on the real server.
#include "server/core/referee/rule.h"

namespace pg::server {

class KickOffPositionRule : public RefereeRule {
 public:
  using RefereeRule::RefereeRule;
  void analyse() override;
};

}  // namespace pg::server
