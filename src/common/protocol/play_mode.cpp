#include "common/protocol/play_mode.h"

#include <array>

namespace pg {
namespace {

constexpr std::array<std::string_view, kPlayModeCount> kNames = {
    "",
    "before_kick_off", "time_over", "play_on", "kick_off_l", "kick_off_r", "kick_in_l", "kick_in_r",
    "free_kick_l", "free_kick_r", "corner_kick_l", "corner_kick_r", "goal_kick_l", "goal_kick_r",
    "goal_l", "goal_r", "drop_ball", "offside_l", "offside_r", "penalty_kick_l", "penalty_kick_r",
    "first_half_over", "pause", "human_judge", "foul_charge_l", "foul_charge_r", "foul_push_l", "foul_push_r",
    "foul_multiple_attack_l", "foul_multiple_attack_r", "foul_ballout_l", "foul_ballout_r",
    "back_pass_l", "back_pass_r", "free_kick_fault_l", "free_kick_fault_r", "catch_fault_l", "catch_fault_r",
    "indirect_free_kick_l", "indirect_free_kick_r", "penalty_setup_l", "penalty_setup_r",
    "penalty_ready_l", "penalty_ready_r", "penalty_taken_l", "penalty_taken_r",
    "penalty_miss_l", "penalty_miss_r", "penalty_score_l", "penalty_score_r",
    "illegal_defense_l", "illegal_defense_r",
};

bool in(PlayMode m, std::initializer_list<PlayMode> set) {
  for (PlayMode s : set)
    if (s == m) return true;
  return false;
}

}  // namespace

std::string_view toString(PlayMode mode) { return kNames[static_cast<std::size_t>(mode)]; }

std::optional<PlayMode> parsePlayMode(std::string_view text) {
  for (int i = 1; i < kPlayModeCount; ++i)
    if (kNames[static_cast<std::size_t>(i)] == text) return static_cast<PlayMode>(i);
  return std::nullopt;
}

std::optional<Side> modeSide(PlayMode mode) {
  const std::string_view name = toString(mode);
  if (name.ends_with("_l")) return Side::Left;
  if (name.ends_with("_r")) return Side::Right;
  return std::nullopt;
}

PlayMode mirrored(PlayMode mode) {
  const auto side = modeSide(mode);
  if (!side) return mode;
  // Every sided mode is a (left, right) pair of consecutive enumerators, left first.
  const int i = static_cast<int>(mode);
  return static_cast<PlayMode>(*side == Side::Left ? i + 1 : i - 1);
}

PlayMode withSide(PlayMode left_variant, Side side) {
  return side == Side::Left ? left_variant : mirrored(left_variant);
}

bool isSetPlayFor(PlayMode mode, Side side) {
  if (modeSide(mode) != side) return false;
  return in(mode, {PlayMode::KickOffLeft, PlayMode::KickOffRight, PlayMode::KickInLeft, PlayMode::KickInRight,
                   PlayMode::FreeKickLeft, PlayMode::FreeKickRight, PlayMode::CornerKickLeft,
                   PlayMode::CornerKickRight, PlayMode::GoalKickLeft, PlayMode::GoalKickRight,
                   PlayMode::IndirectFreeKickLeft, PlayMode::IndirectFreeKickRight, PlayMode::PenaltyKickLeft,
                   PlayMode::PenaltyKickRight});
}

bool isOffenceBy(PlayMode mode, Side side) {
  if (modeSide(mode) != side) return false;
  return in(mode, {PlayMode::OffsideLeft, PlayMode::OffsideRight, PlayMode::FoulChargeLeft,
                   PlayMode::FoulChargeRight, PlayMode::FoulPushLeft, PlayMode::FoulPushRight,
                   PlayMode::FoulMultipleAttackLeft, PlayMode::FoulMultipleAttackRight, PlayMode::FoulBallOutLeft,
                   PlayMode::FoulBallOutRight, PlayMode::BackPassLeft, PlayMode::BackPassRight,
                   PlayMode::FreeKickFaultLeft, PlayMode::FreeKickFaultRight, PlayMode::CatchFaultLeft,
                   PlayMode::CatchFaultRight, PlayMode::IllegalDefenseLeft, PlayMode::IllegalDefenseRight});
}

bool ballAwardedTo(PlayMode mode, Side side) { return isSetPlayFor(mode, side) || isOffenceBy(mode, opposite(side)); }

}  // namespace pg
