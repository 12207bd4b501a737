#include "agent/demeer5.h"

#include <algorithm>
#include <cmath>

#include "agent/set_play.h"
#include "formations/strategic_position.h"

namespace pg {
namespace {

constexpr double kGoalWidth = 14.02;
constexpr double kPenaltyX = 52.5 - 16.5;             // UvA's PENALTY_X
constexpr double kRectangleX = -52.5 + 0.7 * 16.5;     // the front of deMeer5_goalie's rectangle
constexpr double kRectangleHalfY = 40.32 / 4.0;        // PENALTY_AREA_WIDTH / 4
constexpr double kStaminaMax = 8000.0;
constexpr double kRecoverDecThr = 0.3;
// UvA's player.conf: cycles_catch_wait 20, player_when_to_turn 7, max_y_percentage 0.8.
constexpr int kCyclesCatchWait = 20;
constexpr double kWhenToTurn = 7.0;
constexpr double kMaxYPercentage = 0.8;

bool deadBallFor(const Situation& s, Side side) { return ballAwardedTo(s.mode, side); }

// UvA's getTimeSinceLastCatch as the goalkeeper's situation tells it: cycles since our goalie caught
// the ball (our free kick with the ball at its feet in the penalty area) or since our goal kick began
// (WorldModel::setPlayMode sets the catch time then too); large otherwise.
int cyclesSinceCatch(const Situation& s) {
  const bool goal_kick = s.mode == withSide(PlayMode::GoalKickLeft, s.our_side);
  const bool caught = s.self_goalie && s.ourFreeKick() && s.ball_kickable && inOwnPenaltyArea(s.ball_pos);
  return goal_kick || caught ? s.cycles_in_mode : 1000;
}

// Kick-off formation spot: FT_INITIAL has no attraction; x at most -2 before kick-off.
Vec2 initialPosition(const Situation& s, const FormationSet& formations) {
  Vec2 home = formations.kickOff().home[std::clamp(s.self_unum, 1, kTeamSize) - 1];
  home.x() = std::min(home.x(), -2.0);
  return home;
}

Intent kickAtGoalCorner(const Situation& s) { return intent::Shoot{deMeer5ShotTarget(s.cycle)}; }

Intent kickableFieldPlayer(const Situation& s, DecisionContext& c) {
  if (c.settings.learners_pass && c.formations.isLearner(s.self_unum)) return kickableAction(s, c);
  return kickAtGoalCorner(s);
}

// Stamina at which deMeer5 stops running to its position (recover_dec_thr * stamina_max + 800) and
// chases the ball at 30 * recovery instead of in full (+ 200).
constexpr double kPositioningStamina = kRecoverDecThr * kStaminaMax + 800.0;
constexpr double kChaseStamina = kRecoverDecThr * kStaminaMax + 200.0;

}  // namespace

bool uvaBeforeKickOff(PlayMode m) {
  return m == PlayMode::BeforeKickOff || m == PlayMode::GoalLeft || m == PlayMode::GoalRight ||
         m == PlayMode::KickOffLeft || m == PlayMode::KickOffRight;
}

Vec2 deMeer5ShotTarget(int cycle) {
  return Vec2(52.5, (-1 + 2 * (((cycle % 2) + 2) % 2)) * 0.4 * kGoalWidth);
}

bool fastestTeammateToBall(const Situation& s) {
  if (s.self_intercept_cycles >= 0) {
    for (const KnownPlayer& m : s.teammates)
      if (m.intercept_cycles >= 0 && m.intercept_cycles < s.self_intercept_cycles) return false;
    return true;
  }
  for (const KnownPlayer& m : s.teammates)
    if (m.intercept_cycles >= 0) return false;
  // Nobody reaches it within the horizon: the nearest counts as fastest.
  const double own = (s.self_pos - s.ball_pos).norm();
  return std::none_of(s.teammates.begin(), s.teammates.end(),
                      [&](const KnownPlayer& m) { return (m.pos - s.ball_pos).norm() < own; });
}

bool uvaBallOurs(const Situation& s) {
  int ours = s.self_intercept_cycles;
  for (const KnownPlayer& m : s.teammates)
    if (m.intercept_cycles >= 0 && (ours < 0 || m.intercept_cycles < ours)) ours = m.intercept_cycles;
  if (ours >= 0 || s.fastest_opponent_cycles >= 0)
    return ours >= 0 && (s.fastest_opponent_cycles < 0 || ours <= s.fastest_opponent_cycles);
  return ballNearestToUs(s);
}

Vec2 goalieRectanglePoint(const Vec2& ball) {
  const Vec2 goal(-52.5, 0.0);
  const Vec2 d = ball - goal;
  Vec2 p;
  if (std::fabs(d.x()) < 1e-9) {
    p = Vec2(kRectangleX, d.y() >= 0.0 ? 1e9 : -1e9);  // a ball on the goal line: beside the goal
  } else {
    p = goal + d * ((kRectangleX - goal.x()) / d.x());
  }
  if (p.y() > kRectangleHalfY || p.y() < -kRectangleHalfY) {
    const double side = p.y() > kRectangleHalfY ? kRectangleHalfY : -kRectangleHalfY;
    // The side line y = +-10.08 (UvA's lineLeft / lineRight); a ball level with the goal centre
    // cannot come here (it met the front).
    p = std::fabs(d.y()) < 1e-9 ? Vec2(kRectangleX, side) : Vec2(goal.x() + d.x() * (side / d.y()), side);
  }
  p.x() = std::max(p.x(), -49.0);
  return p;
}

Vec2 uvaStrategicPosition(const Situation& s, const FormationSet& formations, const DecisionSettings& settings) {
  if (uvaBeforeKickOff(s.mode)) return initialPosition(s, formations);
  const Side us = s.our_side, them = opposite(s.our_side);
  const bool ours = uvaBallOurs(s);
  Vec2 ball = s.ball_pos;
  double max_x = std::max(-0.5, offsideLineOf(s) - 1.5);
  if (settings.max_x_to_ball_when_ours && ours && s.self_pos.x() < ball.x()) max_x = std::max(max_x, ball.x());
  const bool goal_kick_them = s.mode == withSide(PlayMode::GoalKickLeft, them);
  const bool goal_kick_us = s.mode == withSide(PlayMode::GoalKickLeft, us);
  const bool free_kick_us = s.mode == withSide(PlayMode::FreeKickLeft, us);
  const bool free_kick_them = s.mode == withSide(PlayMode::FreeKickLeft, them);
  if (goal_kick_them) max_x = std::min(max_x, kPenaltyX - 1.0);
  else if (s.mode == withSide(PlayMode::OffsideLeft, us)) max_x = ball.x() - 0.5;

  // The ball the position is computed for, moved where the restart will send it.
  if (goal_kick_us || (s.self_goalie && cyclesSinceCatch(s) < kCyclesCatchWait + 5) ||
      (free_kick_us && ball.x() < -kPenaltyX))
    ball.x() = -52.5 / 2 + 5.0;
  else if (goal_kick_them || (free_kick_them && ball.x() > kPenaltyX))
    ball.x() = kPenaltyX - 10.0;
  else if (free_kick_them)
    ball.x() -= 5.0;
  else if (ours && !deadBallFor(s, us) && !deadBallFor(s, them))
    ball.x() += settings.possession_shift;
  else if (ball.x() < -kPenaltyX + 5.0)
    ball += s.ball_vel * (1.0 + 0.94 + 0.94 * 0.94);  // predictPosAfterNrCycles(ball, 3)

  const int index = std::clamp(s.self_unum, 1, kTeamSize) - 1;
  const Formation& f = formations.play();
  const Role& role = formations.roles()[f.role[index]];
  Vec2 pos = f.home[index] + role.attraction.cwiseProduct(ball);
  const double max_y = 0.5 * kMaxYPercentage * 68.0;
  pos.y() = std::clamp(pos.y(), -max_y, max_y);
  if (role.behind_ball && pos.x() > ball.x()) pos.x() = ball.x();
  pos.x() = std::clamp(pos.x(), role.min_x, role.max_x);
  pos.x() = std::min(pos.x(), max_x);
  return pos;
}

Intent decideDeMeer5(const Situation& s, DecisionContext& c) {
  if (s.self_goalie) return decideDeMeer5Goalie(s, c);
  if (uvaBeforeKickOff(s.mode)) {
    if (s.ourKickOff() && s.self_unum == kickOffTaker(c.formations)) {
      if (s.ball_kickable) return kickAtGoalCorner(s);
      return intent::InterceptBall{true};
    }
    // UvA teleports whenever it is more than 2 m off; (move) works only before kick-off and after a goal.
    if (s.moveAllowed() && (initialPosition(s, c.formations) - s.self_pos).norm() > 2.0)
      return intent::Teleport{initialPosition(s, c.formations)};
    return intent::TurnTo{Vec2::Zero(), 1.0};
  }
  if (!s.ball_known) return intent::SearchBall{};
  if (s.ball_kickable) return kickableFieldPlayer(s, c);
  if (fastestTeammateToBall(s) && !deadBallFor(s, opposite(s.our_side))) {
    if (s.stamina < kChaseStamina) return intent::InterceptBall{true, 30.0 * s.recovery};
    return intent::InterceptBall{true};
  }
  const Vec2 target = c.settings.uva_strategic_position ? uvaStrategicPosition(s, c.formations, c.settings)
                                                        : strategicPositionOf(s, c.formations, c.settings);
  if ((target - s.self_pos).norm() > 1.5 + std::fabs(s.self_pos.x() - s.ball_pos.x()) / 10.0) {
    if (s.stamina > kPositioningStamina) return intent::GoTo{target, 100.0, 0.3, kWhenToTurn};
    return intent::FaceBall{0.0};
  }
  return intent::FaceBall{1.0};
}

Intent decideDeMeer5Goalie(const Situation& s, DecisionContext& c) {
  if (uvaBeforeKickOff(s.mode)) {
    if (s.moveAllowed() && (initialPosition(s, c.formations) - s.self_pos).norm() > 2.0)
      return intent::Teleport{initialPosition(s, c.formations)};
    return intent::TurnTo{Vec2::Zero(), 1.0};
  }
  if (!s.ball_known) return intent::SearchBall{};
  const Side them = opposite(s.our_side);
  const bool free_kick_them = s.mode == withSide(PlayMode::FreeKickLeft, them);
  const bool corner_them = s.mode == withSide(PlayMode::CornerKickLeft, them);
  if (s.mode == PlayMode::PlayOn || free_kick_them || corner_them) {
    if (s.ball_catchable && (!s.ball_last_touched_by_us || c.settings.goalie_catches_teammates_ball))
      return intent::Catch{};
    if (s.ball_kickable) return intent::Clear{Vec2(0.0, 2.0 * s.self_pos.y()), 2.0};
    // Fastest of all players, the point where it gets the ball inside our penalty area.
    const bool fastest_of_all = s.self_intercept_cycles >= 0 && fastestTeammateToBall(s) &&
                                (s.fastest_opponent_cycles < 0 || s.self_intercept_cycles <= s.fastest_opponent_cycles);
    if (fastest_of_all && inOwnPenaltyArea(s.self_intercept_pos)) return intent::InterceptBall{true, 100.0, true};
    const Vec2 spot = goalieRectanglePoint(s.ball_pos);
    if ((spot - s.self_pos).norm() > 0.5) return intent::GoTo{spot, 100.0, 0.3, kWhenToTurn};
    return intent::FaceBall{0.0};
  }
  const bool free_kick_us = s.ourFreeKick();
  const bool goal_kick_us = s.mode == withSide(PlayMode::GoalKickLeft, s.our_side);
  if (free_kick_us || goal_kick_us) {
    if (s.ball_kickable) {
      const int since = cyclesSinceCatch(s);
      if (since == 25 && free_kick_us) {
        // To the rectangle corner with fewer opponents within 15 m (the ball comes along).
        const Vec2 right(kRectangleX, kRectangleHalfY), left(kRectangleX, -kRectangleHalfY);
        int near_right = 0, near_left = 0;
        for (const KnownPlayer& o : s.opponents) {
          if ((o.pos - right).norm() < 15.0) ++near_right;
          if ((o.pos - left).norm() < 15.0) ++near_left;
        }
        return intent::Teleport{near_right < near_left ? right : left};
      }
      if (since > 28) return intent::Clear{Vec2(0.0, 2.0 * s.self_pos.y()), 2.0};
      if (since < 25) return intent::TurnTo{Vec2(0.0, s.self_pos.y()), 10.0};
      return intent::FaceBall{360.0};  // 26..28: no body command, the head on the ball
    }
    if (goal_kick_us) return intent::InterceptBall{true, 100.0, true};
    return intent::FaceBall{360.0};
  }
  return intent::FaceBall{0.0};
}

}  // namespace pg
