// Which remembered players the decision sees: every one with confidence > 0 (passgrad), or only those
// with confidence >= UvA's player_conf_thr 0.85, i.e. seen in the last 15 cycles (uva2003).
#include <gtest/gtest.h>

#include "agent/situation_builder.h"

namespace pg {
namespace {

// Teammate 8 and opponent 3 seen at time 1, then body senses only, up to `now`.
WorldModel seenOnceThenBlind(int now) {
  WorldModel wm("Alpha");
  wm.applyInit({false, Side::Left, 7, PlayMode::PlayOn});
  BodySense body;
  body.time = 1;
  wm.applyBodySense(body);
  VisualObservation see;
  see.time = 1;
  see.landmarks.push_back({0, 10.0, 0.0, 0.0, 0.0});
  see.lines.push_back({1, 62.5, 90.0});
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
  wm.applySee(see);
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

}  // namespace
}  // namespace pg
