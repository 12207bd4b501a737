// Which remembered players the decision sees: every one with confidence > 0 (passgrad), or only those
// with confidence >= UvA's player_conf_thr 0.85, i.e. seen in the last 15 cycles (uva2003).
#include <gtest/gtest.h>

#include <algorithm>
#include <utility>

#include "agent/decision.h"
#include "agent/situation_builder.h"

namespace pg {
namespace {

// Number 7 of team Alpha in play on, its body sensed at time 1, and a see at time 1 of one flag and a
// line (which localise it) with `see`'s other objects.
WorldModel number7Seeing(VisualObservation see) {
  WorldModel wm("Alpha");
  wm.applyInit({false, Side::Left, 7, PlayMode::PlayOn});
  BodySense body;
  body.time = 1;
  wm.applyBodySense(body);
  see.time = 1;
  see.landmarks.push_back({0, 10.0, 0.0, 0.0, 0.0});
  see.lines.push_back({1, 62.5, 90.0});
  wm.applySee(see);
  return wm;
}

// Teammate 8 and opponent 3 seen at time 1, then body senses only, up to `now`.
WorldModel seenOnceThenBlind(int now) {
  VisualObservation see;
  SeenPlayer mate, opponent;
  mate.team = "Alpha";
  mate.unum = 8;
  mate.dist = 15.0;
  mate.dir = 20.0;
  opponent.team = "Beta";
  opponent.unum = 3;
  opponent.dist = 25.0;
  opponent.dir = -10.0;
  see.players = {mate, opponent};
  WorldModel wm = number7Seeing(see);
  BodySense body;
  for (int t = 2; t <= now; ++t) {
    body.time = t;
    wm.applyBodySense(body);
  }
  return wm;
}

TEST(SituationBuilder, Uva2003KnowsOnlyPlayersSeenInTheLast15Cycles) {
  const WorldModel at16 = seenOnceThenBlind(16);  // age 15: confidence 0.85
  const Situation s16 = situationFrom(at16, 0, 0.85);
  EXPECT_EQ(s16.teammates.size(), 1u);
  EXPECT_EQ(s16.opponents.size(), 1u);
  const WorldModel at17 = seenOnceThenBlind(17);  // age 16: 0.84
  const Situation s17 = situationFrom(at17, 0, 0.85);
  EXPECT_TRUE(s17.teammates.empty());
  EXPECT_TRUE(s17.opponents.empty());
  // passgrad: still known until the confidence reaches 0 (age 100).
  EXPECT_EQ(situationFrom(at17, 0, 0.0).teammates.size(), 1u);
  EXPECT_EQ(situationFrom(at17, 0, 0.0).opponents.size(), 1u);
  const WorldModel at101 = seenOnceThenBlind(101);
  EXPECT_TRUE(situationFrom(at101, 0, 0.0).teammates.empty());
  // The learner's view is built from the same filtered lists.
  EXPECT_EQ(worldViewFrom(s16).teammates.size(), 1u);
  EXPECT_TRUE(worldViewFrom(s17).opponents.empty());
}

// Self (number 7) at about (-41.5, 0) sees the ball 12 m ahead and teammates 2..6 at other distances
// from it: some nearer the ball than self, some farther.
WorldModel ballAndTeammates(double ball_dir) {
  VisualObservation see;
  SeenBall ball;
  ball.dist = 12.0;
  ball.dir = ball_dir;
  see.ball = ball;
  const std::pair<double, double> mates[] = {{5.0, 30.0}, {9.0, -10.0}, {14.0, 5.0}, {25.0, -30.0}, {40.0, 0.0}};
  for (int k = 0; k < 5; ++k) {
    SeenPlayer mate;
    mate.team = "Alpha";
    mate.unum = 2 + k;
    mate.dist = mates[k].first;
    mate.dir = mates[k].second;
    see.players.push_back(mate);
  }
  return number7Seeing(see);
}

// A teammate's estimate only decides who goes for the ball when it beats our own, so situationFrom
// stops it one cycle short of ours: the estimates within that horizon are the full ones, the others
// are -1, and the choice is the same as with every estimate in full.
TEST(SituationBuilder, TeammateInterceptsLookNoFurtherThanOneCycleShortOfOurs) {
  int bounded = 0, kept = 0;
  for (const double ball_dir : {-40.0, -10.0, 0.0, 15.0, 35.0}) {
    const WorldModel wm = ballAndTeammates(ball_dir);
    const Situation s = situationFrom(wm, 0, 0.0);
    ASSERT_TRUE(s.ball_known);
    ASSERT_GE(s.self_intercept_cycles, 0) << ball_dir;
    ASSERT_EQ(s.teammates.size(), 5u);
    Situation full = s;
    for (KnownPlayer& k : full.teammates) {
      const Player* p = wm.teammate(k.unum);
      ASSERT_NE(p, nullptr);
      const int cycles = wm.playerIntercept(*p).cycles;
      const auto bounded_one = std::find_if(s.teammates.begin(), s.teammates.end(),
                                            [&](const KnownPlayer& b) { return b.unum == k.unum; });
      if (cycles >= 0 && cycles < s.self_intercept_cycles) {
        EXPECT_EQ(bounded_one->intercept_cycles, cycles) << ball_dir << " mate " << k.unum;
        ++kept;
      } else {
        EXPECT_EQ(bounded_one->intercept_cycles, -1) << ball_dir << " mate " << k.unum;
        if (cycles >= 0) ++bounded;
      }
      k.intercept_cycles = cycles;
    }
    EXPECT_EQ(selfInterceptsBall(s), selfInterceptsBall(full)) << ball_dir;
  }
  EXPECT_GT(kept, 0);     // faster teammates were there
  EXPECT_GT(bounded, 0);  // and slower ones whose estimate was cut
}

}  // namespace
}  // namespace pg
