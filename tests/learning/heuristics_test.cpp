// Every branch and border of U1..U5 as method.md and the paper's appendix define them.
#include "learning/heuristics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace pg::learning {
namespace {

const Vec2 kPasser{0.0, 0.0};

PassCandidate passTo(Vec2 r, std::optional<int> seen = 0) { return PassCandidate{false, r, seen}; }
PassCandidate unknownReceiver() { return PassCandidate{false, std::nullopt, std::nullopt}; }
PassCandidate self(Vec2 p = kPasser) { return PassCandidate{true, p, 0}; }

Vec2 atAngle(double deg, double dist) { return polar(dist, AngleDeg(deg)); }

// --- U1 case table (eq. 7) ---------------------------------------------------------------
TEST(U1AgainstOpponent, DiffBordersAt10_20_30WhenOpponentIsNearer) {
  EXPECT_EQ(u1AgainstOpponent(30.0, 5.0, 20.0), 9.0);  // 20 < diff <= 30
  EXPECT_EQ(u1AgainstOpponent(std::nextafter(30.0, 100.0), 5.0, 20.0), 10.0);
  EXPECT_EQ(u1AgainstOpponent(20.0, 5.0, 20.0), 7.0);  // 10 < diff <= 20
  EXPECT_EQ(u1AgainstOpponent(std::nextafter(20.0, 100.0), 5.0, 20.0), 9.0);
  EXPECT_EQ(u1AgainstOpponent(10.0, 5.0, 20.0), 4.0);  // diff <= 10
  EXPECT_EQ(u1AgainstOpponent(std::nextafter(10.0, 100.0), 5.0, 20.0), 7.0);
  EXPECT_EQ(u1AgainstOpponent(0.0, 5.0, 20.0), 4.0);
}

TEST(U1AgainstOpponent, OpponentFartherThanReceiverIsHarmless) {
  EXPECT_EQ(u1AgainstOpponent(0.0, 20.5, 20.0), 10.0);
  EXPECT_EQ(u1AgainstOpponent(25.0, 21.0, 20.0), 10.0);
}

TEST(U1AgainstOpponent, OppDistEqualToAgentDistFallsToElse) {
  for (double d : {0.0, 5.0, 10.0, 15.0, 20.0, 25.0, 30.0}) EXPECT_EQ(u1AgainstOpponent(d, 20.0, 20.0), 2.0) << d;
  EXPECT_EQ(u1AgainstOpponent(31.0, 20.0, 20.0), 10.0);  // outside the 30-degree course anyway
}

// --- U1 on positions ---------------------------------------------------------------------
TEST(U1PassCourse, DiffIsTheAngleBetweenPassAndOpponentDirections) {
  EXPECT_NEAR(diff(kPasser, {20, 0}, atAngle(25.0, 7.0)), 25.0, 1e-9);
  EXPECT_NEAR(diff(kPasser, {20, 0}, atAngle(-170.0, 7.0)), 170.0, 1e-9);
  EXPECT_NEAR(diff(kPasser, atAngle(170.0, 5.0), atAngle(-170.0, 7.0)), 20.0, 1e-9);  // folded over +-180
  EXPECT_NEAR(agentDist(kPasser, {3, 4}), 5.0, 1e-12);
  EXPECT_NEAR(oppDist({1, 1}, {4, 5}), 5.0, 1e-12);
}

TEST(U1PassCourse, EachBandOnTheField) {
  const Vec2 r{20, 0};
  EXPECT_EQ(u1PassCourse(kPasser, passTo(r), std::vector<Vec2>{atAngle(5.0, 10.0)}), 4.0);
  EXPECT_EQ(u1PassCourse(kPasser, passTo(r), std::vector<Vec2>{atAngle(-15.0, 10.0)}), 7.0);
  EXPECT_EQ(u1PassCourse(kPasser, passTo(r), std::vector<Vec2>{atAngle(25.0, 10.0)}), 9.0);
  EXPECT_EQ(u1PassCourse(kPasser, passTo(r), std::vector<Vec2>{atAngle(35.0, 10.0)}), 10.0);
  EXPECT_EQ(u1PassCourse(kPasser, passTo(r), std::vector<Vec2>{atAngle(0.0, 25.0)}), 10.0);  // beyond R
  EXPECT_EQ(u1PassCourse(kPasser, passTo(r), std::vector<Vec2>{atAngle(3.0, 20.0)}), 2.0);   // as far as R
}

TEST(U1PassCourse, SmallestOverOpponents) {
  const std::vector<Vec2> opponents{atAngle(25.0, 10.0), atAngle(-5.0, 8.0), atAngle(90.0, 3.0)};
  EXPECT_EQ(u1PassCourse(kPasser, passTo({20, 0}), opponents), 4.0);
}

TEST(U1PassCourse, NoOpponentSelfAndUnknownReceiver) {
  EXPECT_EQ(u1PassCourse(kPasser, passTo({20, 0}), {}), 10.0);
  EXPECT_EQ(u1PassCourse(kPasser, self(), std::vector<Vec2>{atAngle(0.0, 1.0)}), 10.0);
  EXPECT_EQ(u1PassCourse(kPasser, unknownReceiver(), std::vector<Vec2>{atAngle(0.0, 1.0)}), 2.0);
  EXPECT_EQ(u1PassCourse(kPasser, unknownReceiver(), {}), 2.0);
}

// --- U2 (eq. 8) --------------------------------------------------------------------------
TEST(U2NearestOpponent, BorderAt30AndLinearBelow) {
  const Vec2 r{10, 10};
  EXPECT_EQ(minDist(r, std::vector<Vec2>{{40, 10}, {10, 50}}).value(), 30.0);
  EXPECT_EQ(u2NearestOpponent(passTo(r), std::vector<Vec2>{{40, 10}}), 10.0);  // min_dist = 30
  EXPECT_NEAR(u2NearestOpponent(passTo(r), std::vector<Vec2>{{39, 10}}), 9.8, 1e-12);
  EXPECT_NEAR(u2NearestOpponent(passTo(r), std::vector<Vec2>{{10, 25}, {10, 50}}), 7.0, 1e-12);
  EXPECT_EQ(u2NearestOpponent(passTo(r), std::vector<Vec2>{{10, 10}}), 4.0);  // on the receiver
  EXPECT_EQ(u2NearestOpponent(passTo(r), std::vector<Vec2>{{60, 10}}), 10.0);
}

TEST(U2NearestOpponent, NoOpponentAndUnknownReceiver) {
  EXPECT_FALSE(minDist({0, 0}, {}).has_value());
  EXPECT_EQ(u2NearestOpponent(passTo({0, 0}), {}), 10.0);
  EXPECT_EQ(u2NearestOpponent(unknownReceiver(), std::vector<Vec2>{{1, 1}}), 2.0);
}

// --- U3 (eq. 9) --------------------------------------------------------------------------
std::vector<Vec2> around(Vec2 c, std::size_t n, double radius) {
  std::vector<Vec2> out;
  for (std::size_t i = 0; i < n; ++i) out.push_back(c + atAngle(36.0 * static_cast<double>(i), radius));
  return out;
}

TEST(U3Crowding, CountsOpponentsWithin10Metres) {
  const Vec2 r{-20, 5};
  EXPECT_EQ(u3Crowding(passTo(r), {}), 10.0);
  EXPECT_EQ(opponentsNum(r, std::vector<Vec2>{{-10, 5}}), 1u);  // exactly 10 m: within
  EXPECT_EQ(u3Crowding(passTo(r), std::vector<Vec2>{{-10, 5}}), 9.0);
  EXPECT_EQ(u3Crowding(passTo(r), std::vector<Vec2>{{-9.999, 5}, {-10.001, 5}}), 9.0);  // 10.001 m, 9.999 m
  EXPECT_EQ(opponentsNum(r, std::vector<Vec2>{{std::nextafter(-10.0, 0.0), 5}}), 0u);  // a hair beyond 10 m
  EXPECT_EQ(u3Crowding(passTo(r), around(r, 3, 9.0)), 7.0);
}

TEST(U3Crowding, TenAndElevenOpponents) {
  const Vec2 r{0, 0};
  auto ten = around(r, 10, 5.0);
  EXPECT_EQ(opponentsNum(r, ten), 10u);
  EXPECT_EQ(u3Crowding(passTo(r), ten), 0.0);  // 10 - 10
  auto nine = around(r, 9, 5.0);
  EXPECT_EQ(u3Crowding(passTo(r), nine), 1.0);
  auto eleven = ten;
  eleven.push_back({0, 0});
  EXPECT_EQ(opponentsNum(r, eleven), 11u);
  EXPECT_EQ(u3Crowding(passTo(r), eleven), 0.0);  // the else branch
  EXPECT_EQ(u3Crowding(unknownReceiver(), nine), 0.0);
}

// --- U4 (eq. 10) -------------------------------------------------------------------------
TEST(U4Attack, BorderAt40MetresFromTheGoalMouthCentre) {
  EXPECT_EQ(goalDist({52.5, 0}), 0.0);
  EXPECT_EQ(u4Attack(passTo({52.5, 0})), 10.0);
  EXPECT_EQ(goalDist({12.5, 0}), 40.0);
  EXPECT_EQ(u4Attack(passTo({12.5, 0})), 6.0);                           // goal_dist = 40
  EXPECT_EQ(u4Attack(passTo({12.5 - 1e-9, 0})), 2.0);  // just beyond 40
  EXPECT_NEAR(u4Attack(passTo({52.5 - 24.0, 7.0})), 7.5, 1e-12);         // goal_dist 25
  EXPECT_EQ(u4Attack(passTo({-52.5, 0})), 2.0);
  EXPECT_EQ(u4Attack(unknownReceiver()), 2.0);
}

// --- U5 (eq. 11, 12) ---------------------------------------------------------------------
TEST(U5Certainty, ConfidenceFromTheAgeOfTheLastSighting) {
  EXPECT_EQ(confidence(500, 500), 1.0);
  EXPECT_EQ(confidence(600, 500), 0.0);
  EXPECT_EQ(confidence(750, 500), 0.0);
  EXPECT_DOUBLE_EQ(confidence(550, 500), 0.5);
  EXPECT_EQ(confidence(499, 500), 1.0);  // a sighting "from the future" is capped
  EXPECT_EQ(u5Certainty(passTo({1, 1}, 500), 500), 10.0);  // 0 cycles old
  EXPECT_EQ(u5Certainty(passTo({1, 1}, 400), 500), 0.0);   // 100 cycles old
  EXPECT_NEAR(u5Certainty(passTo({1, 1}, 470), 500), 7.0, 1e-12);
  EXPECT_EQ(u5Certainty(passTo({1, 1}, std::nullopt), 500), 0.0);
  EXPECT_EQ(u5Certainty(self(), 500), 9.0);
}

// --- all five ----------------------------------------------------------------------------
TEST(EvaluateHeuristics, SelfIsAPassToThePasser) {
  const Vec2 passer{30, 0};
  const std::vector<Vec2> opponents{{35, 0}, {30, 8}};
  // Self: U1 = 10 (dribble), U2 from the passer (5 m: 10 - 25/5 = 5), U3 two within 10 m,
  // U4 goal_dist 22.5 -> 7.75, U5 = 9. The receiver given for self is ignored.
  const auto u = evaluateHeuristics(passer, PassCandidate{true, Vec2{-50, 0}, 0}, opponents, 100);
  EXPECT_EQ(u[0], 10.0);
  EXPECT_NEAR(u[1], 5.0, 1e-12);
  EXPECT_EQ(u[2], 8.0);
  EXPECT_NEAR(u[3], 7.75, 1e-12);
  EXPECT_EQ(u[4], 9.0);
}

TEST(EvaluateHeuristics, EveryValueStaysInZeroToTen) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> x(-52.5, 52.5), y(-34.0, 34.0);
  for (int trial = 0; trial < 500; ++trial) {
    std::vector<Vec2> opponents;
    for (int i = 0; i < trial % 12; ++i) opponents.push_back({x(rng), y(rng)});
    const auto u = evaluateHeuristics({x(rng), y(rng)}, passTo({x(rng), y(rng)}, trial % 150), opponents, 120);
    for (double v : u) {
      EXPECT_GE(v, 0.0);
      EXPECT_LE(v, 10.0);
    }
  }
}

}  // namespace
}  // namespace pg::learning
