#pragma once
// The referee's play modes with their wire strings (spec section 8.3), and what a mode means for a side.
#include <optional>
#include <string_view>

#include "common/geom/side.h"

namespace pg {

enum class PlayMode {
  Unknown = 0,
  BeforeKickOff, TimeOver, PlayOn, KickOffLeft, KickOffRight, KickInLeft, KickInRight,
  FreeKickLeft, FreeKickRight, CornerKickLeft, CornerKickRight, GoalKickLeft, GoalKickRight,
  GoalLeft, GoalRight, DropBall, OffsideLeft, OffsideRight, PenaltyKickLeft, PenaltyKickRight,
  FirstHalfOver, Pause, HumanJudge, FoulChargeLeft, FoulChargeRight, FoulPushLeft, FoulPushRight,
  FoulMultipleAttackLeft, FoulMultipleAttackRight, FoulBallOutLeft, FoulBallOutRight,
  BackPassLeft, BackPassRight, FreeKickFaultLeft, FreeKickFaultRight, CatchFaultLeft, CatchFaultRight,
  IndirectFreeKickLeft, IndirectFreeKickRight, PenaltySetupLeft, PenaltySetupRight,
  PenaltyReadyLeft, PenaltyReadyRight, PenaltyTakenLeft, PenaltyTakenRight,
  PenaltyMissLeft, PenaltyMissRight, PenaltyScoreLeft, PenaltyScoreRight,
  IllegalDefenseLeft, IllegalDefenseRight,
};
inline constexpr int kPlayModeCount = static_cast<int>(PlayMode::IllegalDefenseRight) + 1;

std::string_view toString(PlayMode mode);
std::optional<PlayMode> parsePlayMode(std::string_view text);

// The side named by a mode's suffix (the kicker for set plays, the offender for offences), if any.
std::optional<Side> modeSide(PlayMode mode);
// The same mode with the other suffix (kick_in_l <-> kick_in_r); modes without a side map to themselves.
PlayMode mirrored(PlayMode mode);
PlayMode withSide(PlayMode left_variant, Side side);

// A restart that `side` takes: kick-off, kick-in, free kick, corner, goal kick, indirect free kick.
bool isSetPlayFor(PlayMode mode, Side side);
// An offence by `side` (offside, foul, back pass, free kick fault, catch fault, illegal defence): the
// other side gets the restart.
bool isOffenceBy(PlayMode mode, Side side);
// True when the referee gives the ball to `side` (its set play, or the other side's offence).
bool ballAwardedTo(PlayMode mode, Side side);

}  // namespace pg
