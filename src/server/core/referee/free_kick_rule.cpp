#include "server/core/referee/free_kick_rule.h"

#include <algorithm>
#include <cmath>

#include "server/core/mode_clock.h"
#include "server/core/referee/field_areas.h"
#include "server/core/simulation.h"

namespace pg::server {
namespace {

constexpr int kAfterFaultWait = 30;
constexpr int kClearPlayerTime = 5;

bool isGoalKick(PlayMode pm) { return pm == PlayMode::GoalKickLeft || pm == PlayMode::GoalKickRight; }

// Restarts that end in play_on when the ball is played (and time out into a drop ball).
bool isFreeKickLike(PlayMode pm) {
  switch (pm) {
    case PlayMode::KickOffLeft: case PlayMode::KickOffRight: case PlayMode::KickInLeft: case PlayMode::KickInRight:
    case PlayMode::FreeKickLeft: case PlayMode::FreeKickRight: case PlayMode::CornerKickLeft:
    case PlayMode::CornerKickRight: case PlayMode::IndirectFreeKickLeft: case PlayMode::IndirectFreeKickRight:
      return true;
    default:
      return false;
  }
}

std::optional<Side> goalKickSide(PlayMode pm) {
  if (pm == PlayMode::GoalKickLeft) return Side::Left;
  if (pm == PlayMode::GoalKickRight) return Side::Right;
  return std::nullopt;
}

}  // namespace

bool FreeKickRule::kickTakerDashedSince() const {
  return kick_taker_ && sim_.state().player(*kick_taker_).counters.dash > kick_taker_dashes_;
}

void FreeKickRule::kickTaken(PlayerId kicker, double) {
  const PlayMode pm = sim_.state().game.play_mode;
  const bool faults = sim_.serverParam().free_kick_faults;
  if (const auto gk_side = goalKickSide(pm)) {
    if (kicker.side != *gk_side) {  // an opponent played the ball: retake
      awardGoalKick(sim_, *gk_side, sim_.state().ball.pos);
      goal_kick_count_ = -1;
      kick_taken_ = false;
      return;
    }
    if (kick_taken_ && kick_taker_ && *kick_taker_ == kicker && kickTakerDashedSince() && faults) {
      sim_.mutableState().player(kicker).flags.free_kick_fault = true;
      callFreeKickFault(kicker.side);
    }
    kick_taken_ = true;
    kick_taker_ = kicker;
    kick_taker_dashes_ = sim_.state().player(kicker).counters.dash;
    return;
  }
  if (pm == PlayMode::OffsideLeft || pm == PlayMode::OffsideRight) return;
  if (pm != PlayMode::PlayOn) {
    kick_taken_ = true;
    kick_taker_ = kicker;
    kick_taker_dashes_ = sim_.state().player(kicker).counters.dash;
    sim_.changePlayMode(PlayMode::PlayOn);
    return;
  }
  if (!kick_taken_) return;
  if (kick_taker_ && *kick_taker_ == kicker && faults) {
    if (kickTakerDashedSince()) {
      sim_.mutableState().player(kicker).flags.free_kick_fault = true;
      callFreeKickFault(kicker.side);
    }
  } else {
    kick_taken_ = false;
  }
}

void FreeKickRule::ballTouched(PlayerId player) {
  const PlayMode pm = sim_.state().game.play_mode;
  if (const auto gk_side = goalKickSide(pm); gk_side && player.side != *gk_side) {
    awardGoalKick(sim_, *gk_side, sim_.state().ball.pos);
    goal_kick_count_ = -1;
    kick_taken_ = false;
    return;
  }
  if (!kick_taken_) return;
  if (kick_taker_ && *kick_taker_ == player && sim_.serverParam().free_kick_faults) {
    if (kickTakerDashedSince()) {
      sim_.mutableState().player(player).flags.free_kick_fault = true;
      callFreeKickFault(player.side);
    }
  } else {
    kick_taken_ = false;
  }
}

void FreeKickRule::callFreeKickFault(Side offender) {
  const Vec2 pos = moveOutOfPenalty(offender, truncateToPitch(sim_.state().ball.pos));
  sim_.clearBallCatcher();
  sim_.placeBall(withSide(PlayMode::FreeKickFaultLeft, offender), opposite(offender), pos);
  after_fault_time_ = 0;
}

void FreeKickRule::analyseFault(Side offender) {
  ++after_fault_time_;
  if (after_fault_time_ > kAfterFaultWait - kClearPlayerTime) clearPlayersFromBall(sim_, offender);
  if (after_fault_time_ > kAfterFaultWait) sim_.changePlayMode(withSide(PlayMode::FreeKickLeft, opposite(offender)));
}

// Opponents inside the penalty area (grown by their size) go to its nearest edge, or to its front
// edge when the nearest edge would be the goal line.
void FreeKickRule::placePlayersForGoalKick() {
  const PlayMode pm = sim_.state().game.play_mode;
  const Side kicker = pm == PlayMode::GoalKickLeft ? Side::Left : Side::Right;
  const double sign = kicker == Side::Left ? -1.0 : 1.0;  // the kicking side's goal is at sign * 52.5
  constexpr double half_len = ServerParam::kPitchLength * 0.5;
  constexpr double pen_len = ServerParam::kPenaltyAreaLength;
  constexpr double pen_half = ServerParam::kPenaltyAreaWidth * 0.5;
  const double x_lo = sign < 0 ? -half_len : half_len - pen_len;
  const double x_hi = sign < 0 ? -half_len + pen_len : half_len;
  for (PlayerState& p : sim_.mutableState().players) {
    if (!p.enabled || p.id.side == kicker) continue;
    const double size = sim_.typeOf(p.id).player_size;
    const double l = x_lo - size, r = x_hi + size, t = -pen_half - size, b = pen_half + size;
    if (p.pos.x() < l || p.pos.x() > r || p.pos.y() < t || p.pos.y() > b) continue;
    Vec2 np = p.pos;
    if (std::min(std::fabs(np.x() - l), std::fabs(np.x() - r)) < std::min(std::fabs(np.y() - t), std::fabs(np.y() - b)))
      np.x() = std::fabs(np.x() - l) < std::fabs(np.x() - r) ? l : r;
    else
      np.y() = std::fabs(np.y() - t) < std::fabs(np.y() - b) ? t : b;
    if (np.x() * sign >= half_len) np.x() = (half_len - pen_len - size) * sign;
    p.pos = np;
  }
}

void FreeKickRule::analyse() {
  const PlayMode pm = sim_.state().game.play_mode;
  if (pm == PlayMode::FreeKickFaultLeft) return analyseFault(Side::Left);
  if (pm == PlayMode::FreeKickFaultRight) return analyseFault(Side::Right);
  if (pm == PlayMode::BackPassLeft || pm == PlayMode::BackPassRight || pm == PlayMode::CatchFaultLeft ||
      pm == PlayMode::CatchFaultRight)
    return;
  const ServerParam& sp = sim_.serverParam();
  if (isGoalKick(pm)) {
    placePlayersForGoalKick();
    sim_.placePlayersInField();
    if (!inPenaltyArea(std::nullopt, sim_.state().ball.pos, sp.ball_size)) {
      sim_.changePlayMode(PlayMode::PlayOn);
    } else if (!(kick_taken_ && sp.proper_goal_kicks)) {
      if (timer_ > -1) --timer_;
      if (timer_ == 0) awardDropBall(sim_, sim_.state().ball.pos);
    }
    return;
  }
  if (pm != PlayMode::PlayOn && !isClockStopped(pm) && sim_.state().ball.vel != Vec2(0.0, 0.0))
    sim_.changePlayMode(PlayMode::PlayOn);
  sim_.placePlayersInField();
  // Note: before_kick_off and goal_l/r are not excluded here (the real referee clears around the
  // ball in them too, away from the side that will kick off).
  const bool clears = pm != PlayMode::PlayOn && pm != PlayMode::TimeOver && !isGoalKick(pm) &&
                      (!isClockStopped(pm) || pm == PlayMode::BeforeKickOff || pm == PlayMode::GoalLeft ||
                       pm == PlayMode::GoalRight);
  if (clears) {
    const auto kicker = sim_.kickOffSide();
    clearPlayersFromBall(sim_, kicker ? std::optional<Side>(opposite(*kicker)) : std::nullopt);
  }
  if (isFreeKickLike(pm)) {
    if (timer_ > -1) --timer_;
    if (timer_ == 0) awardDropBall(sim_, sim_.state().ball.pos);
  }
}

void FreeKickRule::playModeChange(PlayMode mode) {
  if (mode != PlayMode::PlayOn) kick_taken_ = false;
  if (isFreeKickLike(mode) || isGoalKick(mode)) {
    clearPlayersFromBall(sim_, opposite(*modeSide(mode)));
  } else if (mode == PlayMode::DropBall) {
    clearPlayersFromBall(sim_, std::nullopt);
  }
  if (isGoalKick(mode)) {
    timer_ = sim_.serverParam().drop_ball_time;
    goal_kick_count_ = isGoalKick(sim_.state().game.play_mode) ? goal_kick_count_ + 1 : 0;
  } else {
    goal_kick_count_ = 0;
  }
  if (isFreeKickLike(mode)) timer_ = sim_.serverParam().drop_ball_time;
  if (!isFreeKickLike(mode) && !isGoalKick(mode)) timer_ = -1;
  if (mode == PlayMode::FreeKickFaultLeft || mode == PlayMode::FreeKickFaultRight) {
    sim_.clearBallCatcher();
    after_fault_time_ = 0;
  }
}

}  // namespace pg::server
