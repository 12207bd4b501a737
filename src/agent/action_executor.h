#pragma once
// Turns the decision of the cycle into the commands to send, using the skills. The body command comes
// from the intent; the neck and view follow the ball (skills::withLook).
#include "agent/intent.h"
#include "skills/skills.h"
#include "worldmodel/command.h"
#include "worldmodel/world_model.h"

namespace pg {

struct ExecutionSettings {
  double positioning_reserve = 2600.0;  // stamina kept when running to a position or dribbling
  double chase_reserve = 1500.0;        // stamina kept when going for the ball
  int max_kicks = 3;                    // kicks a pass, shot or clearance plan may still take (1..3)
  skills::PassKick pass;                // end speed and lead of passes (base-team profile)
  // Base-team profile: kicks by UvA's one-cycle kickTo instead of the kick planner (kick-skill = uva).
  bool uva_kick = false;
  // Base-team profile: the head always on the ball, no change_view (look = uva).
  bool uva_look = false;
  // Base-team profile: UvA's intercept (BasicPlayer::intercept; intercept = uva).
  bool uva_intercept = false;
};

// intercept_memory: what UvA's intercept keeps from one cycle to the next (its last interception
// point); the agent owns it, null: none kept.
BodyCommand bodyCommandFor(const Intent& intent, const WorldModel& wm, const ExecutionSettings& settings,
                           skills::UvaInterceptMemory* intercept_memory = nullptr);
CommandSet commandsFor(const Intent& intent, const WorldModel& wm, const ExecutionSettings& settings,
                       skills::UvaInterceptMemory* intercept_memory = nullptr);

}  // namespace pg
