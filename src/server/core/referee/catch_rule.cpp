#include "server/core/referee/catch_rule.h"

#include "server/core/referee/field_areas.h"
#include "server/core/simulation.h"

namespace pg::server {
namespace {

constexpr int kAfterBackPassWait = 30;
constexpr int kAfterCatchFaultWait = 30;
constexpr int kClearPlayerTime = 5;

bool goalOrOver(PlayMode pm) {
  return pm == PlayMode::GoalLeft || pm == PlayMode::GoalRight || pm == PlayMode::TimeOver;
}

}  // namespace

void CatchRule::markTouch(Side side) {
  team_touched_[sideIndex(side)] = true;
  // Both teams played the ball this cycle: nobody can have passed it back.
  if (team_touched_[0] && team_touched_[1]) {
    last_back_passer_.reset();
    before_last_back_passer_.reset();
  }
}

void CatchRule::kickTaken(PlayerId kicker, double) {
  markTouch(kicker.side);
  if (team_touched_[0] && team_touched_[1]) return;
  if (!last_back_passer_ || !(*last_back_passer_ == kicker)) {
    before_last_back_passer_ = last_back_passer_;
    last_back_passer_ = kicker;
  }
  last_back_passer_time_ = sim_.state().game.time;
}

void CatchRule::ballTouched(PlayerId player) { markTouch(player.side); }

bool CatchRule::outsideOwnArea(Side side) const {
  return !inPenaltyArea(side, sim_.state().ball.pos, sim_.serverParam().ball_size);
}

// A teammate played the ball last. Not a back pass when the goalie itself played it after an
// opponent, or (for catches) when that pass and the catch happened in the same cycle.
bool CatchRule::isBackPass(PlayerId goalie, bool same_cycle_excuses) const {
  if (!sim_.serverParam().back_passes || !last_back_passer_ || last_back_passer_->side != goalie.side) return false;
  if (*last_back_passer_ == goalie && before_last_back_passer_ && before_last_back_passer_->side != goalie.side)
    return false;
  if (same_cycle_excuses && sim_.state().game.time == last_back_passer_time_ &&
      (!before_last_back_passer_ || before_last_back_passer_->side != goalie.side))
    return false;
  return true;
}

void CatchRule::ballCaught(PlayerId goalie) {
  const PlayMode pm = sim_.state().game.play_mode;
  if (!goalOrOver(pm) && outsideOwnArea(goalie.side)) {
    callCatchFault(goalie.side);
    return;
  }
  if (!goalOrOver(pm) && isBackPass(goalie, true)) {
    sim_.mutableState().player(*last_back_passer_).flags.back_pass = true;
    callBackPass(goalie.side);
    return;
  }
  last_back_passer_.reset();
  before_last_back_passer_.reset();
  awardFreeKick(sim_, goalie.side, sim_.state().ball.pos);
}

void CatchRule::ballPunched(PlayerId goalie) {
  const PlayMode pm = sim_.state().game.play_mode;
  if (!goalOrOver(pm) && outsideOwnArea(goalie.side)) {
    callCatchFault(goalie.side);
    return;
  }
  if (!goalOrOver(pm) && sim_.state().game.time != last_back_passer_time_ && isBackPass(goalie, false)) {
    sim_.mutableState().player(*last_back_passer_).flags.back_pass = true;
    callBackPass(goalie.side);
    return;
  }
  if (!goalOrOver(pm) && sim_.state().game.time != last_back_passer_time_ && last_back_passer_ &&
      last_back_passer_->side == goalie.side && sim_.serverParam().back_passes)
    return;  // the goalie's own play after an opponent: keep the history
  last_back_passer_.reset();
  before_last_back_passer_.reset();
}

bool CatchRule::analyseOffence(PlayMode pm) {
  auto run = [&](int& timer, int wait, Side offender, PlayMode restart) {
    ++timer;
    if (timer > wait - kClearPlayerTime) clearPlayersFromBall(sim_, offender);
    if (timer > wait) sim_.changePlayMode(restart);
  };
  switch (pm) {
    case PlayMode::BackPassLeft:
      run(after_back_pass_time_, kAfterBackPassWait, Side::Left, PlayMode::IndirectFreeKickRight);
      return true;
    case PlayMode::BackPassRight:
      run(after_back_pass_time_, kAfterBackPassWait, Side::Right, PlayMode::IndirectFreeKickLeft);
      return true;
    case PlayMode::CatchFaultLeft:
      run(after_catch_fault_time_, kAfterCatchFaultWait, Side::Left, PlayMode::FreeKickRight);
      return true;
    case PlayMode::CatchFaultRight:
      run(after_catch_fault_time_, kAfterCatchFaultWait, Side::Right, PlayMode::FreeKickLeft);
      return true;
    default:
      return false;
  }
}

void CatchRule::analyse() {
  const PlayMode pm = sim_.state().game.play_mode;
  team_touched_[0] = team_touched_[1] = false;
  if (analyseOffence(pm)) return;
  const auto& holder = sim_.state().ball_holder;
  if (holder && !goalOrOver(pm) && outsideOwnArea(holder->side)) callCatchFault(holder->side);
}

void CatchRule::playModeChange(PlayMode mode) {
  if (mode != PlayMode::PlayOn) {
    before_last_back_passer_.reset();
    last_back_passer_.reset();
  }
  if (mode == PlayMode::BackPassLeft || mode == PlayMode::BackPassRight) {
    sim_.clearBallCatcher();
    after_back_pass_time_ = 0;
  } else if (mode == PlayMode::CatchFaultLeft || mode == PlayMode::CatchFaultRight) {
    sim_.clearBallCatcher();
    after_catch_fault_time_ = 0;
  }
}

void CatchRule::callBackPass(Side goalie_side) {
  const Vec2 pos = moveOutOfGoalArea(goalie_side, truncateToPitch(sim_.state().ball.pos));
  sim_.clearBallCatcher();
  sim_.placeBall(withSide(PlayMode::BackPassLeft, goalie_side), opposite(goalie_side), pos);
  last_back_passer_.reset();
  after_back_pass_time_ = 0;
}

void CatchRule::callCatchFault(Side side) {
  const Vec2 pos = moveOutOfPenalty(side, truncateToPitch(sim_.state().ball.pos));
  sim_.clearBallCatcher();
  sim_.placeBall(withSide(PlayMode::CatchFaultLeft, side), opposite(side), pos);
  after_catch_fault_time_ = 0;
}

}  // namespace pg::server
