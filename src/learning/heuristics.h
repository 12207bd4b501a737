#pragma once
// The five pass heuristics U1..U5 of the paper's appendix (each in [0, 10]), as restated exactly in
// docs/method.md. Each heuristic is one short function over the passer's own world model, and
// the quantities of the appendix (diff, AgentDist, OppDist, min_dist, OpponentsNum, goal_dist,
// confidence) are functions of their own so the tests can pin every branch and border.
#include <array>
#include <cstddef>
#include <optional>
#include <span>

#include "common/geom/vector2.h"

namespace pg::learning {

inline constexpr std::size_t kHeuristicCount = 5;
using HeuristicValues = std::array<double, kHeuristicCount>;  // U1..U5 of one action

// One action of the passer: a pass to a teammate, or "self" (dribble: receiver = passer).
struct PassCandidate {
  bool is_self = false;
  std::optional<Vec2> receiver;        // nullopt: the passer cannot tell where the receiver is
  std::optional<int> last_seen_cycle;  // nullopt: the passer never saw the receiver
};

// --- the appendix's quantities -------------------------------------------------------------
// Angle between the pass direction (P -> R) and the direction to the opponent (P -> o), in [0, 180].
double diff(const Vec2& passer, const Vec2& receiver, const Vec2& opponent);
double agentDist(const Vec2& passer, const Vec2& receiver);
double oppDist(const Vec2& passer, const Vec2& opponent);
// Distance from the receiver to its nearest opponent; nullopt when no opponent is known.
std::optional<double> minDist(const Vec2& receiver, std::span<const Vec2> opponents);
// Opponents within 10 m (inclusive) of the receiver.
std::size_t opponentsNum(const Vec2& receiver, std::span<const Vec2> opponents);
// Distance from the receiver to the centre of the opponent goal mouth (+52.5, 0).
double goalDist(const Vec2& receiver);
// max(1 - (current - last_seen)/100, 0), also capped at 1 for a last_seen in the future.
double confidence(int current_cycle, int last_seen_cycle);

// --- the heuristics ------------------------------------------------------------------------
// U1 against a single opponent, the appendix's case table (eq. 7) for a pass (not self).
double u1AgainstOpponent(double diff_deg, double opp_dist, double agent_dist);
// U1: opponents on the pass course; min over opponents, 10 for self or no opponent, 2 if R unknown.
double u1PassCourse(const Vec2& passer, const PassCandidate& action, std::span<const Vec2> opponents);
// U2: nearest opponent to the receiver (eq. 8); 10 with no opponent, 2 if R unknown.
double u2NearestOpponent(const PassCandidate& action, std::span<const Vec2> opponents);
// U3: crowding around the receiver (eq. 9); 0 if R unknown (the "else" branch).
double u3Crowding(const PassCandidate& action, std::span<const Vec2> opponents);
// U4: attack, nearness of the receiver to the opponent goal (eq. 10); 2 if R unknown (the "else").
double u4Attack(const PassCandidate& action);
// U5: certainty of the receiver's position (eq. 11, 12); 9 for self, 0 if never seen.
double u5Certainty(const PassCandidate& action, int current_cycle);

// U1..U5 of one action, evaluated on the passer's view.
HeuristicValues evaluateHeuristics(const Vec2& passer, const PassCandidate& action,
                                   std::span<const Vec2> opponents, int current_cycle);

}  // namespace pg::learning
