#include "agent/decision.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "agent/demeer5.h"
#include "agent/set_play.h"
#include "formations/strategic_position.h"

namespace pg {
namespace {

constexpr double kGoalHalfWidth = 7.01;  // goal_width / 2

bool isKickOff(PlayMode m) { return m == PlayMode::KickOffLeft || m == PlayMode::KickOffRight; }

// Power for running to a position: hurry only when far and fresh, and stay near the power that
// stamina recovery sustains otherwise (stamina_inc_max 45 per cycle), so that the players still have
// the legs to chase the ball and take set plays late in a half.
double positioningPower(double distance, double stamina) {
  const bool fresh = stamina > 5000.0;
  if (distance > 10.0) return fresh ? 100.0 : 60.0;
  if (distance > 4.0) return fresh ? 60.0 : 45.0;
  return 30.0;
}

Intent goToPosition(const Situation& s, const Vec2& target) {
  const double d = (target - s.self_pos).norm();
  if (d < 1.5) return intent::FaceBall{};
  return intent::GoTo{target, positioningPower(d, s.stamina), 1.5};
}

// Where the goalie sends a caught or controlled ball: up the wing away from most opponents.
Vec2 clearTarget(const Situation& s) {
  int above = 0, below = 0;
  for (const KnownPlayer& o : s.opponents) (o.pos.y() < 0.0 ? above : below)++;
  const double side = above < below ? -1.0 : (below < above ? 1.0 : (s.ball_pos.y() < 0.0 ? -1.0 : 1.0));
  return Vec2(5.0, side * 28.0);
}

Intent setPlayOrPositioning(const Situation& s, DecisionContext& c) {
  Vec2 target = strategicPositionOf(s, c.formations, c.settings);
  const bool ours = s.ourSetPlay() || ballAwardedTo(s.mode, s.our_side);
  const bool theirs = !ours && (s.theirSetPlay() || ballAwardedTo(s.mode, opposite(s.our_side)));
  // Our kick-off is taken by the player placed nearest the centre spot by the kick-off formation: the
  // players' world models may still hold where everyone stood before a goal.
  const bool kick_off_taker = s.ourKickOff() && s.self_unum == kickOffTaker(c.formations);
  if (s.ourSetPlay() && (kick_off_taker || isSetPlayTaker(s, c.settings.set_play_urgency_cycles))) {
    if (s.ball_kickable) return kickableAction(s, c);
    return intent::InterceptBall{true};
  }
  // At a kick-off everyone stays in our half; the keep-away push below then points away from the
  // centre spot, so it cannot bring a player back across the halfway line.
  if (isKickOff(s.mode)) target.x() = std::min(target.x(), -0.5);
  if (theirs) {
    target = keepAwayFromBall(target, s.ball_pos);
    target.x() = std::clamp(target.x(), -51.5, 51.5);
    target.y() = std::clamp(target.y(), -33.0, 33.0);
  }
  return goToPosition(s, target);
}

}  // namespace

bool selfInterceptsBall(const Situation& s) {
  // The goalie only counts as a candidate inside its penalty area, where it would go itself.
  const bool goalie_counts = inOwnPenaltyArea(s.ball_pos);
  int best_mate = -1;
  for (const KnownPlayer& m : s.teammates) {
    if (m.goalie && !goalie_counts) continue;
    if (m.intercept_cycles >= 0 && (best_mate < 0 || m.intercept_cycles < best_mate)) best_mate = m.intercept_cycles;
  }
  if (s.self_intercept_cycles >= 0 || best_mate >= 0) {
    if (s.self_intercept_cycles < 0) return false;
    return best_mate < 0 || s.self_intercept_cycles <= best_mate;
  }
  // No estimate at all (ball too fast or far for the horizon): the nearest goes.
  const double own = (s.self_pos - s.ball_pos).norm();
  return std::none_of(s.teammates.begin(), s.teammates.end(), [&](const KnownPlayer& m) {
    return (!m.goalie || goalie_counts) && (m.pos - s.ball_pos).norm() < own;
  });
}

int kickOffTaker(const FormationSet& formations) {
  int best = 1;
  for (int u = 1; u <= kTeamSize; ++u)
    if (formations.kickOff().home[u - 1].norm() < formations.kickOff().home[best - 1].norm()) best = u;
  return best;
}

double offsideLineOf(const Situation& s) {
  // The second-largest x of the known opponents (the largest again when two share it), 0 with fewer
  // than two; kept as the two largest seen so far instead of sorting a copy every cycle.
  double last = -std::numeric_limits<double>::infinity(), second_last = last;
  for (const KnownPlayer& o : s.opponents) {
    const double x = o.pos.x();
    if (x > last) {
      second_last = last;
      last = x;
    } else if (x > second_last) {
      second_last = x;
    }
  }
  return offsideLineX(s.opponents.size() >= 2 ? second_last : 0.0, s.ball_pos.x());
}

bool ballNearestToUs(const Situation& s) {
  const double own = (s.self_pos - s.ball_pos).squaredNorm();
  double mate = own, opponent = std::numeric_limits<double>::infinity();
  for (const KnownPlayer& m : s.teammates) mate = std::min(mate, (m.pos - s.ball_pos).squaredNorm());
  for (const KnownPlayer& o : s.opponents) opponent = std::min(opponent, (o.pos - s.ball_pos).squaredNorm());
  return mate < opponent;
}

Vec2 strategicPositionOf(const Situation& s, const FormationSet& formations, const DecisionSettings& settings) {
  const Formation& f = s.moveAllowed() ? formations.kickOff() : formations.play();
  const bool possession_rules = settings.possession_shift != 0.0 || settings.max_x_to_ball_when_ours;
  const bool ours = possession_rules && s.ball_known && ballNearestToUs(s);
  Vec2 ball = s.ball_pos;
  // UvA shifts the ball only in play, not at set plays (isDeadBallUs / isDeadBallThem).
  const bool in_play = s.mode == PlayMode::PlayOn || s.mode == PlayMode::DropBall;
  if (ours && in_play) ball.x() += settings.possession_shift;
  double offside_line = offsideLineOf(s);
  PositionLimits limits;
  // UvA raises its dMaxX to the ball's x for a player behind the ball while we have it; here the
  // offside line already counts the ball, so what goes is the onside margin in front of it.
  if (ours && settings.max_x_to_ball_when_ours && s.self_pos.x() < s.ball_pos.x() &&
      offside_line - limits.onside_margin < s.ball_pos.x())
    offside_line = s.ball_pos.x() + limits.onside_margin;
  return strategicPosition(f, formations, s.self_unum, ball, offside_line, limits);
}

Situation passOptionsOf(const Situation& s, const DecisionSettings& settings) {
  if (settings.pass_to_goalie) return s;
  Situation options = s;
  // Our goalkeeper is number 1 (the formation file requires it); its number may be unseen, its flag too.
  std::erase_if(options.teammates, [](const KnownPlayer& m) { return m.goalie || m.unum == 1; });
  return options;
}

Intent kickableAction(const Situation& s, DecisionContext& c) {
  if (s.self_goalie) return intent::Clear{clearTarget(s)};
  if (c.settings.learners_pass && c.formations.isLearner(s.self_unum)) {
    const PassDecision d = c.passes.choose(passOptionsOf(s, c.settings), c.rng);
    if (d.dribble) return intent::Dribble{Vec2(52.5, 0.0)};
    return intent::Pass{d.receiver_unum, d.target};
  }
  std::bernoulli_distribution upper(0.5);
  const double y = kGoalHalfWidth - c.settings.goal_corner_inset;
  return intent::Shoot{Vec2(52.5, upper(c.rng) ? -y : y)};
}

Intent decide(const Situation& s, DecisionContext& c) {
  if (c.settings.strategy == BaseStrategy::DeMeer5) return decideDeMeer5(s, c);
  if (s.moveAllowed()) {
    const Vec2 home = c.formations.kickOff().home[std::clamp(s.self_unum, 1, kTeamSize) - 1];
    if ((home - s.self_pos).norm() > c.settings.teleport_tolerance) return intent::Teleport{home};
    return intent::FaceBall{};
  }
  if (!s.ball_known) return intent::SearchBall{};

  if (s.self_goalie) {
    // A ball last touched by a teammate must not be caught (back pass: an indirect free kick for
    // them); it is played like any ball at the feet, kicked away below.
    if (s.mode == PlayMode::PlayOn && s.ball_catchable &&
        (!s.ball_last_touched_by_us || c.settings.goalie_catches_teammates_ball))
      return intent::Catch{};
    if (s.ourFreeKick() && s.ball_kickable && inOwnPenaltyArea(s.ball_pos)) {
      if (s.cycles_in_mode < c.settings.goalie_hold_cycles) return intent::FaceBall{};
      return intent::Clear{clearTarget(s)};
    }
  }
  if (s.mode != PlayMode::PlayOn && s.mode != PlayMode::DropBall) return setPlayOrPositioning(s, c);

  if (s.ball_kickable) return kickableAction(s, c);
  if (selfInterceptsBall(s) && (!s.self_goalie || inOwnPenaltyArea(s.ball_pos))) return intent::InterceptBall{};
  return goToPosition(s, strategicPositionOf(s, c.formations, c.settings));
}

}  // namespace pg
