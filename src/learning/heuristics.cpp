#include "learning/heuristics.h"

#include <algorithm>

#include "common/geom/circle2.h"
#include "common/geom/spatial_queries.h"
#include "learning/world_view.h"

namespace pg::learning {

// --- quantities ------------------------------------------------------------------------------

double diff(const Vec2& passer, const Vec2& receiver, const Vec2& opponent) {
  return angleBetween(directionOf(receiver - passer), directionOf(opponent - passer));
}

double agentDist(const Vec2& passer, const Vec2& receiver) { return distance(passer, receiver); }

double oppDist(const Vec2& passer, const Vec2& opponent) { return distance(passer, opponent); }

std::optional<double> minDist(const Vec2& receiver, std::span<const Vec2> opponents) {
  const auto nearest = closestTo(opponents, receiver);
  if (!nearest) return std::nullopt;
  return nearest->distance;
}

std::size_t opponentsNum(const Vec2& receiver, std::span<const Vec2> opponents) {
  return countInCircle(opponents, Circle2{receiver, 10.0});
}

double goalDist(const Vec2& receiver) { return distance(receiver, kOpponentGoalCentre); }

// Choice: a last_seen later than the current cycle (clock mismatch) counts as seen now, so the
// confidence stays in [0, 1] and U5 in [0, 10].
double confidence(int current_cycle, int last_seen_cycle) {
  const double age = static_cast<double>(current_cycle - last_seen_cycle);
  return std::clamp(1.0 - age / 100.0, 0.0, 1.0);
}

// --- heuristics ------------------------------------------------------------------------------

// Eq. 7 read literally: the bands need OppDist < AgentDist, so an opponent exactly as far as the
// receiver (OppDist == AgentDist) within 30 degrees falls to "else" (2), as method.md states.
double u1AgainstOpponent(double diff_deg, double opp_dist, double agent_dist) {
  if (diff_deg > 30.0 || opp_dist > agent_dist) return 10.0;
  if (opp_dist < agent_dist) {
    if (diff_deg > 20.0) return 9.0;
    if (diff_deg > 10.0) return 7.0;
    return 4.0;
  }
  return 2.0;
}

double u1PassCourse(const Vec2& passer, const PassCandidate& action, std::span<const Vec2> opponents) {
  if (action.is_self) return 10.0;
  if (!action.receiver) return 2.0;
  const Vec2& receiver = *action.receiver;
  double u1 = 10.0;  // no opponent known
  for (const Vec2& opponent : opponents)
    u1 = std::min(u1, u1AgainstOpponent(diff(passer, receiver, opponent), oppDist(passer, opponent),
                                        agentDist(passer, receiver)));
  return u1;
}

double u2NearestOpponent(const PassCandidate& action, std::span<const Vec2> opponents) {
  if (!action.receiver) return 2.0;
  const auto min_dist = minDist(*action.receiver, opponents);
  if (!min_dist || *min_dist >= 30.0) return 10.0;
  return 10.0 - (30.0 - *min_dist) / 5.0;
}

double u3Crowding(const PassCandidate& action, std::span<const Vec2> opponents) {
  if (!action.receiver) return 0.0;
  const std::size_t n = opponentsNum(*action.receiver, opponents);
  return n <= 10 ? 10.0 - static_cast<double>(n) : 0.0;
}

double u4Attack(const PassCandidate& action) {
  if (!action.receiver) return 2.0;
  const double goal_dist = goalDist(*action.receiver);
  return goal_dist <= 40.0 ? 10.0 - goal_dist / 10.0 : 2.0;
}

double u5Certainty(const PassCandidate& action, int current_cycle) {
  if (action.is_self) return 9.0;
  if (!action.last_seen_cycle) return 0.0;
  return 10.0 * confidence(current_cycle, *action.last_seen_cycle);
}

HeuristicValues evaluateHeuristics(const Vec2& passer, const PassCandidate& action,
                                   std::span<const Vec2> opponents, int current_cycle) {
  // Self is a pass to the passer's own position, whatever the caller put in `receiver`.
  PassCandidate a = action;
  if (a.is_self) a.receiver = passer;
  return {u1PassCourse(passer, a, opponents), u2NearestOpponent(a, opponents), u3Crowding(a, opponents),
          u4Attack(a), u5Certainty(a, current_cycle)};
}

}  // namespace pg::learning
