#include "server/core/referee/offside_rule.h"

#include <algorithm>
#include <cmath>

#include "server/core/referee/field_areas.h"
#include "server/core/simulation.h"

namespace pg::server {
namespace {

constexpr int kAfterOffsideWait = 30;
constexpr int kClearPlayerTime = 5;
constexpr double kHalfLength = ServerParam::kPitchLength * 0.5;
constexpr double kHalfWidth = ServerParam::kPitchWidth * 0.5;

}  // namespace

void OffsideRule::playModeChange(PlayMode mode) {
  if (mode != PlayMode::PlayOn) candidates_.clear();
}

void OffsideRule::checkIntentionalAction(PlayerId kicker) {
  if (!sim_.serverParam().use_offside) return;
  const double area = sim_.serverParam().offside_active_area_size;
  for (const Candidate& c : candidates_) {
    if (c.player == kicker && (sim_.state().player(kicker).pos - sim_.state().ball.pos).norm() < area) {
      offside_pos_ = c.pos;
      callOffside();
      return;
    }
  }
}

void OffsideRule::setOffsideMark(PlayerId kicker, double accel) {
  if (!sim_.serverParam().use_offside) return;
  const GameState& g = sim_.state().game;
  // Two touches in the same cycle make the situation unclear: no marks.
  if (last_kick_time_ == g.time && last_kick_stoppage_ == g.stoppage) {
    last_kicker_side_.reset();
    candidates_.clear();
    return;
  }
  if (last_kick_time_ != g.time) last_kick_accel_ = 0.0;
  last_kick_time_ = g.time;
  last_kick_stoppage_ = g.stoppage;
  if (last_kick_accel_ < accel) {
    last_kicker_side_ = kicker.side;
    last_kick_accel_ = accel;
  }
  for (const Candidate& c : candidates_) {
    if (c.player == kicker) {
      offside_pos_ = c.pos;
      callOffside();
      return;
    }
  }
  candidates_.clear();
  const PlayMode pm = g.play_mode;
  if (pm == PlayMode::GoalKickLeft || pm == PlayMode::GoalKickRight || pm == PlayMode::KickInLeft ||
      pm == PlayMode::KickInRight || pm == PlayMode::CornerKickLeft || pm == PlayMode::CornerKickRight)
    return;

  // Work in the kicker's attacking direction: sign * x grows towards the opponent goal.
  const double sign = kicker.side == Side::Left ? 1.0 : -1.0;
  double first = 0.0, second = 0.0;
  for (const PlayerState& p : sim_.state().players) {
    if (!p.enabled || p.id.side == kicker.side) continue;
    const double x = sign * p.pos.x();
    if (x > second) {
      second = x;
      if (second > first) std::swap(first, second);
    }
  }
  const double line = std::max(second, sign * sim_.state().ball.pos.x());
  for (const PlayerState& p : sim_.state().players) {
    if (!p.enabled || p.id.side != kicker.side || p.id.unum == kicker.unum) continue;
    if (sign * p.pos.x() > line) candidates_.push_back({p.id, Vec2(sign * line, p.pos.y())});
  }
}

void OffsideRule::callOffside() {
  if (!last_kicker_side_) return;
  const double margin = sim_.serverParam().ckick_margin;
  constexpr double ga_len = ServerParam::kGoalAreaLength;
  constexpr double ga_half = ServerParam::kGoalAreaWidth * 0.5;
  const Vec2 op = offside_pos_;
  auto in_goal_area = [&](double sgn) {
    return sgn * op.x() >= kHalfLength - ga_len && sgn * op.x() <= kHalfLength && std::fabs(op.y()) <= ga_half;
  };
  Vec2 pos = op;
  if (op.x() > kHalfLength || in_goal_area(1.0)) {
    pos = Vec2(kHalfLength - ga_len, (op.y() > 0 ? 1 : -1) * ga_half);
  } else if (op.x() < -kHalfLength || in_goal_area(-1.0)) {
    pos = Vec2(-kHalfLength + ga_len, (op.y() > 0 ? 1 : -1) * ga_half);
  } else {
    // Pulled inside the pitch by the corner-kick margin.
    pos = Vec2(std::clamp(op.x(), -kHalfLength + margin, kHalfLength - margin),
               std::clamp(op.y(), -kHalfWidth + margin, kHalfWidth - margin));
  }
  const Side offender = *last_kicker_side_;
  sim_.placeBall(withSide(PlayMode::OffsideLeft, offender), opposite(offender), pos);
  sim_.clearBallCatcher();
  candidates_.clear();
  sim_.placePlayersInField();
  after_offside_time_ = 0;
}

// While the offside mode lasts the offenders stay 2.5 m from the spot and behind the line minus
// offside_kick_margin.
void OffsideRule::keepOffendersAway() {
  const PlayMode pm = sim_.state().game.play_mode;
  const Side offender = pm == PlayMode::OffsideLeft ? Side::Left : Side::Right;
  const double sign = offender == Side::Left ? 1.0 : -1.0;
  const double margin = sim_.serverParam().offside_kick_margin;
  for (PlayerState& p : sim_.mutableState().players) {
    if (!p.enabled || p.id.side != offender) continue;
    const Vec2 d = p.pos - offside_pos_;
    if (d.norm() < 2.5) p.pos = offside_pos_ + (d.norm() > 0 ? d.normalized() : Vec2(1e-10, 1e-10).normalized()) * 2.5;
    if (sign * p.pos.x() > sign * offside_pos_.x()) p.pos.x() = offside_pos_.x() - sign * margin;
  }
}

void OffsideRule::analyse() {
  if (!sim_.serverParam().use_offside) return;
  const PlayMode pm = sim_.state().game.play_mode;
  if (pm == PlayMode::OffsideLeft || pm == PlayMode::OffsideRight) {
    const Side offender = pm == PlayMode::OffsideLeft ? Side::Left : Side::Right;
    ++after_offside_time_;
    if (after_offside_time_ > kAfterOffsideWait - kClearPlayerTime) clearPlayersFromBall(sim_, offender);
    keepOffendersAway();
    if (after_offside_time_ > kAfterOffsideWait) sim_.changePlayMode(withSide(PlayMode::FreeKickLeft, opposite(offender)));
    return;
  }
  if (pm != PlayMode::PlayOn) candidates_.clear();
}

}  // namespace pg::server
