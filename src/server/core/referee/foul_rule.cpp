#include "server/core/referee/foul_rule.h"

#include <cmath>
#include <numbers>
#include <string>

#include "server/core/referee/field_areas.h"
#include "server/core/simulation.h"

namespace pg::server {
namespace {

constexpr int kAfterFoulWait = 30;
constexpr int kClearPlayerTime = 5;

}  // namespace

FoulRule::Verdict FoulRule::checkFoul(PlayerId tackler_id, bool intentional) {
  Verdict v;
  WorldState& ws = sim_.mutableState();
  const PlayerState& tackler = ws.player(tackler_id);
  const Vec2 ball = ws.ball.pos;
  const double ball_dist = (ball - tackler.pos).norm();
  const double ball_angle = std::atan2(ball.y() - tackler.pos.y(), ball.x() - tackler.pos.x());
  const double detect_p = sim_.typeOf(tackler_id).foul_detect_probability;
  const double red_p = sim_.serverParam().red_card_probability;
  for (PlayerState& p : ws.players) {
    if (!p.enabled || p.id.side == tackler_id.side || !sim_.ballKickable(p)) continue;
    bool detected_intentional = false;
    if (intentional) {
      // Every opponent on the ball is frozen by an intentional foul, detected or not.
      p.foul_charged_cycles = sim_.serverParam().foul_cycles;
      p.slots.body_done = true;
      p.flags.foul_charged = true;
      if (sim_.bernoulli(detect_p)) detected_intentional = v.charge = true;
    }
    // "Endangered": dashed last cycle, nearer than the ball, in front of the tackler, facing the ball.
    if (p.slots.dash_cycles < 0) continue;
    Vec2 rel = p.pos - tackler.pos;
    if (rel.norm() > ball_dist) continue;
    rel = rotated(rel, AngleDeg::fromRadians(-ball_angle));
    if (rel.x() < 0.0 || std::fabs(rel.y()) > sim_.typeOf(p.id).player_size + sim_.typeOf(tackler_id).player_size)
      continue;
    const double body_diff = std::fabs(normalizeDeg(p.body_committed - ball_angle * kDegPerRad));
    if (body_diff > 90.0) continue;
    if (intentional) {
      if (detected_intentional) {
        v.yellow = true;
        if (sim_.bernoulli(red_p)) {
          v.yellow = false;
          v.red = true;
        }
      }
    } else if (sim_.bernoulli(detect_p)) {
      v.charge = true;
      if (sim_.bernoulli(red_p)) v.yellow = true;
    }
  }
  return v;
}

void FoulRule::tackleTaken(PlayerId tackler, double, bool foul) {
  const Verdict v = checkFoul(tackler, foul);
  if (v.red || v.yellow) {
    callFoul(tackler);
    giveCard(tackler, v.red);
  } else if (v.charge) {
    callFoul(tackler);
  }
}

void FoulRule::callFoul(PlayerId tackler) {
  Vec2 pos = moveOutOfGoalArea(std::nullopt, truncateToPitch(sim_.state().player(tackler).pos));
  sim_.clearBallCatcher();
  pos = moveOutOfPenalty(opposite(tackler.side), pos);
  sim_.placeBall(withSide(PlayMode::FoulChargeLeft, tackler.side), opposite(tackler.side), pos);
  after_foul_time_ = 0;
}

void FoulRule::giveCard(PlayerId tackler, bool red) {
  PlayerState& p = sim_.mutableState().player(tackler);
  if (!p.enabled) return;
  const std::string who = std::string(1, sideChar(tackler.side)) + "_" + std::to_string(tackler.unum);
  if (!red) {
    sim_.announce("yellow_card_" + who);
    ++p.yellow_cards;
    if (p.yellow_cards < 2) {
      p.card = Card::Yellow;
      return;
    }
  }
  sim_.announce("red_card_" + who);
  p.card = Card::Red;
  sim_.disconnect(tackler);  // a red card removes the player from the game
  p.card = Card::Red;
}

void FoulRule::analyse() {
  const PlayMode pm = sim_.state().game.play_mode;
  Side offender;
  if (pm == PlayMode::FoulChargeLeft || pm == PlayMode::FoulPushLeft) offender = Side::Left;
  else if (pm == PlayMode::FoulChargeRight || pm == PlayMode::FoulPushRight) offender = Side::Right;
  else return;
  ++after_foul_time_;
  if (after_foul_time_ > kAfterFoulWait - kClearPlayerTime) clearPlayersFromBall(sim_, offender);
  if (after_foul_time_ > kAfterFoulWait) {
    const bool in_own_area = inPenaltyArea(offender, sim_.state().ball.pos, sim_.serverParam().ball_size);
    const Side taker = opposite(offender);
    sim_.changePlayMode(withSide(in_own_area ? PlayMode::IndirectFreeKickLeft : PlayMode::FreeKickLeft, taker));
  }
}

void FoulRule::playModeChange(PlayMode mode) {
  if (mode == PlayMode::FoulChargeLeft || mode == PlayMode::FoulChargeRight || mode == PlayMode::FoulPushLeft ||
      mode == PlayMode::FoulPushRight)
    after_foul_time_ = 0;
}

}  // namespace pg::server
