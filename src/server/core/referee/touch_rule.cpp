#include "server/core/referee/touch_rule.h"

#include <cmath>
#include <string>

#include "server/core/referee/field_areas.h"
#include "server/core/simulation.h"

namespace pg::server {
namespace {

constexpr int kAfterGoalWait = 50;
constexpr double kHalfLength = ServerParam::kPitchLength * 0.5;
constexpr double kHalfWidth = ServerParam::kPitchWidth * 0.5;

}  // namespace

void TouchRule::touched(PlayerId player, double accel) {
  const WorldState& ws = sim_.state();
  if (std::fabs(ws.ball.pos.x()) > kHalfLength + sim_.serverParam().ball_size) return;
  if (ws.game.play_mode == PlayMode::PlayOn && last_indirect_kicker_ && !(*last_indirect_kicker_ == player)) {
    last_indirect_kicker_.reset();
    indirect_mode_ = false;
  }
  if (indirect_mode_) last_indirect_kicker_ = player;
  // Within one cycle the strongest kick counts as the last touch.
  if (last_touched_time_ == ws.game.time && last_touched_accel_ <= accel) {
    last_touched_ = player;
    last_touched_accel_ = accel;
  } else if (last_touched_time_ < ws.game.time) {
    last_touched_ = player;
    last_touched_time_ = ws.game.time;
    last_touched_accel_ = accel;
  }
}

void TouchRule::playModeChange(PlayMode mode) {
  if (mode != PlayMode::PlayOn) last_touched_.reset();
  if (mode == PlayMode::IndirectFreeKickLeft || mode == PlayMode::IndirectFreeKickRight) {
    last_indirect_kicker_.reset();
    indirect_mode_ = true;
  } else if (mode != PlayMode::PlayOn && mode != PlayMode::DropBall) {
    last_indirect_kicker_.reset();
    indirect_mode_ = false;
  }
}

void TouchRule::analyse() {
  analyseImpl();
  prev_ball_pos_ = sim_.state().ball.pos;
}

bool TouchRule::crossesGoalLine(Side goal_side) const {
  const ServerParam& sp = sim_.serverParam();
  const Vec2 ball = sim_.state().ball.pos;
  const Vec2 prev = prev_ball_pos_;
  const double line = kHalfLength + sp.ball_size;
  const double mouth = sp.goal_width * 0.5 + ServerParam::kGoalPostRadius;
  if (prev.x() == ball.x()) return false;
  if (std::fabs(ball.x()) <= line || std::fabs(prev.x()) > line) return false;
  const double sign = goal_side == Side::Left ? -1.0 : 1.0;
  if (sign * ball.x() <= 0) return false;
  if (std::fabs(prev.y()) > mouth && std::fabs(prev.x()) > kHalfLength) return false;
  // Where the path meets the goal line.
  const double gradient = (ball.y() - prev.y()) / (ball.x() - prev.x());
  const double y = prev.y() + gradient * (sign * line - prev.x());
  return std::fabs(y) <= mouth;
}

bool TouchRule::checkGoal() {
  if (indirect_mode_) return false;
  const WorldState& ws = sim_.state();
  const ServerParam& sp = sim_.serverParam();
  if (std::fabs(ws.ball.pos.x()) <= kHalfLength + sp.ball_size) return false;
  for (Side goal_side : {Side::Left, Side::Right}) {
    // A ball held by the defending goalie cannot be a goal against its own team's opponents.
    const bool holder_blocks = ws.ball_holder && ws.ball_holder->side != goal_side;
    if (holder_blocks || !crossesGoalLine(goal_side)) continue;
    const Side scorer = opposite(goal_side);
    sim_.score(scorer);
    sim_.announce("goal_" + std::string(1, sideChar(scorer)) + "_" + std::to_string(ws.game.score[sideIndex(scorer)]));
    after_goal_time_ = 0;
    sim_.placeBall(goal_side, ws.ball.pos);  // the conceding side kicks off
    if (sp.half_time >= 0 && sp.golden_goal && ws.game.time >= sp.normalTimeCycles())
      sim_.changePlayMode(PlayMode::TimeOver);
    else
      sim_.changePlayMode(withSide(PlayMode::GoalLeft, scorer));
    return true;
  }
  return false;
}

void TouchRule::analyseImpl() {
  const PlayMode pm = sim_.state().game.play_mode;
  if (pm == PlayMode::GoalLeft || pm == PlayMode::GoalRight) {
    if (++after_goal_time_ > kAfterGoalWait) {
      const Side kicker = pm == PlayMode::GoalLeft ? Side::Right : Side::Left;
      sim_.placeBall(withSide(PlayMode::KickOffLeft, kicker), kicker, Vec2(0.0, 0.0));
      placePlayersInTheirField(sim_);
    }
    return;
  }
  if (pm == PlayMode::TimeOver || checkGoal()) return;
  const ServerParam& sp = sim_.serverParam();
  const Vec2 ball = sim_.state().ball.pos;
  const bool touched = last_touched_.has_value();
  const Side toucher = touched ? last_touched_->side : Side::Left;
  if (std::fabs(ball.x()) > kHalfLength + sp.ball_size) {
    const Side defender = ball.x() > 0 ? Side::Right : Side::Left;
    if (touched && toucher == defender) {
      awardCornerKick(sim_, opposite(defender), ball);
    } else if (!sim_.state().ball_holder) {
      awardGoalKick(sim_, defender, ball);
    }
  } else if (std::fabs(ball.y()) > kHalfWidth + sp.ball_size) {
    if (!touched) awardDropBall(sim_, ball);
    else awardKickIn(sim_, opposite(toucher), ball);
  }
}

}  // namespace pg::server
