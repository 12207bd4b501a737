#pragma once
// How a step treats the game clock in each play mode (spec 2.4). One place for the classification
// that the step, the time referee and the set-play referee all use.
#include "common/protocol/play_mode.h"

namespace pg::server {

// Offence and goal modes: objects move, but the time waits until the referee ends the mode.
inline bool isStoppageMode(PlayMode pm) {
  switch (pm) {
    case PlayMode::GoalLeft: case PlayMode::GoalRight: case PlayMode::OffsideLeft: case PlayMode::OffsideRight:
    case PlayMode::IllegalDefenseLeft: case PlayMode::IllegalDefenseRight: case PlayMode::FoulChargeLeft:
    case PlayMode::FoulChargeRight: case PlayMode::FoulPushLeft: case PlayMode::FoulPushRight:
    case PlayMode::BackPassLeft: case PlayMode::BackPassRight: case PlayMode::FreeKickFaultLeft:
    case PlayMode::FreeKickFaultRight: case PlayMode::CatchFaultLeft: case PlayMode::CatchFaultRight:
      return true;
    default:
      return false;
  }
}

// Every mode whose clock stands still: the stoppage modes plus before_kick_off and time_over.
inline bool isClockStopped(PlayMode pm) {
  return pm == PlayMode::BeforeKickOff || pm == PlayMode::TimeOver || isStoppageMode(pm);
}

}  // namespace pg::server
