// Players that should be in view but are missing from a see: our fade rule and UvA's removeGhosts.
#include <gtest/gtest.h>

#include "worldmodel/world_model.h"

namespace pg {
namespace {

SeenPlayer sighting(const std::string& team, int unum, double dist, double dir, bool goalie = false) {
  SeenPlayer p;
  p.team = team;
  p.unum = unum;
  p.dist = dist;
  p.dir = dir;
  p.goalie = goalie;
  return p;
}

// We stand at (-10, 0) with the head towards +x (normal view, 120 degrees); `players` are seen at
// time 1, then nothing but the flag until `until`, when a see shows no player.
struct Scene {
  WorldModel wm{"Alpha"};
  explicit Scene(GhostRemoval rule) {
    wm.setGhostRemoval(rule);
    wm.applyInit({false, Side::Left, 7, PlayMode::PlayOn});
  }
  void step(int t, const std::vector<SeenPlayer>& players, bool with_see = true) {
    BodySense body;
    body.time = t;
    wm.applyBodySense(body);
    if (!with_see) return;
    VisualObservation see;
    see.time = t;
    see.landmarks.push_back({0, 10.0, 0.0, 0.0, 0.0});
    see.lines.push_back({1, 62.5, 90.0});
    see.players = players;
    wm.applySee(see);
  }
};

TEST(GhostRemoval, FadeHalvesTheConfidenceOfBothTeams) {
  Scene s(GhostRemoval::Fade);
  s.step(1, {sighting("Beta", 3, 20.0, 0.0), sighting("Alpha", 8, 20.0, 10.0)});
  s.step(2, {});
  ASSERT_NE(s.wm.opponent(3), nullptr);
  EXPECT_DOUBLE_EQ(s.wm.opponent(3)->confidence(2), 0.5);
  EXPECT_DOUBLE_EQ(s.wm.teammate(8)->confidence(2), 0.5);
}

TEST(GhostRemoval, ConeEdgeForgetsAnOpponentDeepInsideTheCone) {
  Scene s(GhostRemoval::ConeEdge);
  s.step(1, {sighting("Beta", 3, 20.0, 0.0), sighting("Alpha", 8, 20.0, 10.0), sighting("Beta", 1, 20.0, -5.0, true)});
  s.step(2, {});
  ASSERT_NE(s.wm.opponent(3), nullptr);
  EXPECT_DOUBLE_EQ(s.wm.opponent(3)->confidence(2), 0.0);
  // Teammates and the opponent goalie are left alone (their confidence decays by age only).
  EXPECT_DOUBLE_EQ(s.wm.teammate(8)->confidence(2), 0.99);
  EXPECT_DOUBLE_EQ(s.wm.opponent(1)->confidence(2), 0.99);
}

TEST(GhostRemoval, ConeEdgeMovesAnOpponentNearTheEdgeOntoIt) {
  // The normal view is 120 degrees wide; 0.65 * 60 = 39 degrees is the inner cone. At 30 degrees
  // (within 20 of its edge) the opponent is put on the real edge (60 degrees) at the same 10 m, if it
  // could have run there: the chord is 2 * 10 * sin(15 deg) = 5.18 m, 5 steps at 1.05 m per step.
  Scene s(GhostRemoval::ConeEdge);
  s.step(1, {sighting("Beta", 3, 10.0, 30.0)});
  const Vec2 seen_at = s.wm.opponent(3)->pos;
  for (int t = 2; t <= 4; ++t) s.step(t, {}, false);
  s.step(5, {});  // 4 steps since the sighting: too far to have run, left where it was
  EXPECT_LT((s.wm.opponent(3)->pos - seen_at).norm(), 0.2);
  s.step(6, {});  // now 5 steps
  const Vec2 edge = s.wm.self().pos + polar(10.0, s.wm.self().head() + AngleDeg(60.0));
  EXPECT_LT((s.wm.opponent(3)->pos - edge).norm(), 0.2) << s.wm.opponent(3)->pos.transpose();
  EXPECT_DOUBLE_EQ(s.wm.opponent(3)->confidence(6), 0.95);  // moved, not forgotten
  // Outside the inner cone (45 degrees): not touched at all.
  Scene t(GhostRemoval::ConeEdge);
  t.step(1, {sighting("Beta", 4, 10.0, 45.0)});
  const Vec2 before = t.wm.opponent(4)->pos;
  t.step(6, {});
  EXPECT_LT((t.wm.opponent(4)->pos - before).norm(), 0.2);
  EXPECT_DOUBLE_EQ(t.wm.opponent(4)->confidence(6), 0.95);
}

}  // namespace
}  // namespace pg
