// Cases of the see grammar the real-server samples do not contain: the close forms (B)/(F)/(P)
// behind the observer, the t/k flags, the line limit inside/outside the pitch.
#include <gtest/gtest.h>

#include <regex>

#include "server/sensors/visual_sensor.h"

namespace pg::server {
namespace {

struct Scene {
  ServerParam sp;
  std::vector<PlayerType> types = std::vector<PlayerType>(18, PlayerType::fromServerParam(ServerParam{}));
  WorldState world;
  Scene() {
    world.game.team_names = {"Alpha", "Beta"};
    for (int i = 0; i < kMaxPlayers; ++i) world.players[static_cast<std::size_t>(i)].id = PlayerId::fromIndex(i);
  }
  PlayerState& add(PlayerId id, Vec2 pos, double body = 0.0) {
    PlayerState& p = world.player(id);
    p.connected = p.enabled = p.synch_see = true;
    p.pos = pos;
    p.body_committed = body;
    return p;
  }
  std::string see(PlayerId who) {
    VisualSensor sensor(sp, types);
    std::mt19937_64 rng(3);
    MessageBuffer out;
    sensor.build(world, who, rng, out);
    return std::string(out.view());
  }
};

int count(const std::string& text, const std::string& part) {
  int n = 0;
  for (auto at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
  return n;
}

TEST(VisualSensor, CloseObjectsBehindUseTheCapitalForms) {
  Scene s;
  s.add({Side::Left, 1}, {1.0, 0.0});
  s.add({Side::Right, 4}, {-1.0, 0.0});
  s.world.ball.pos = {0.5, 0.0};
  const std::string see = s.see({Side::Left, 1});
  EXPECT_NE(see.find(" ((F) 1 180)"), std::string::npos) << see;  // (f c), 1 m behind
  EXPECT_NE(see.find(" ((B) 0.5 180)"), std::string::npos) << see;
  EXPECT_NE(see.find(" ((P) 2 180)"), std::string::npos) << see;
  EXPECT_EQ(see.find("\"Beta\""), std::string::npos) << see;
}

TEST(VisualSensor, TackleAndKickFlagsFollowNamedPlayers) {
  Scene s;
  s.add({Side::Left, 1}, {0.0, 0.0});
  s.add({Side::Left, 2}, {5.0, 0.0}).tackle_cycles = 3;
  PlayerState& kicker = s.add({Side::Right, 7}, {5.0, 2.0}, 180.0);
  kicker.goalie = true;
  kicker.slots.kick_cycles = 0;
  const std::string see = s.see({Side::Left, 1});
  EXPECT_TRUE(std::regex_search(see, std::regex(R"(\(\(p "Alpha" 2\) 5 0 [-0-9. ]+ t\))"))) << see;
  EXPECT_TRUE(std::regex_search(see, std::regex(R"(\(\(p "Beta" 7 goalie\) 5.5 22 [-0-9. ]+ 180 180 k\))"))) << see;
}

TEST(VisualSensor, AtMostOneLineInsideThePitchAndTwoOutside) {
  Scene s;
  s.add({Side::Left, 1}, {-50.0, -30.0}, -135.0);  // inside, facing the corner: two lines in front
  EXPECT_EQ(count(s.see({Side::Left, 1}), "((l "), 1);
  // Outside the corner, looking in: the line of sight meets the left line (at y = -33.4) and the far
  // bottom line, not the top line (met at x = -52.8, beyond the pitch).
  s.add({Side::Left, 1}, {-54.0, -36.0}, 60.0);
  const std::string outside = s.see({Side::Left, 1});
  EXPECT_EQ(count(outside, "((l "), 2) << outside;
  EXPECT_NE(outside.find("((l l)"), std::string::npos) << outside;
  EXPECT_NE(outside.find("((l b)"), std::string::npos) << outside;
}

TEST(VisualSensor, ViewWidthsAndSynchIntervals) {
  ServerParam sp;
  PlayerState p;
  p.synch_see = true;
  for (auto [w, angle, every] : {std::tuple{ViewWidth::Narrow, 60.0, 1}, std::tuple{ViewWidth::Normal, 120.0, 2},
                                 std::tuple{ViewWidth::Wide, 180.0, 3}}) {
    p.view_width = w;
    EXPECT_EQ(viewAngleDeg(p, sp), angle);
    EXPECT_EQ(synchSeeInterval(w), every);
  }
  p.synch_see = false;
  p.view_width = ViewWidth::Narrow;
  EXPECT_EQ(viewAngleDeg(p, sp), 45.0);
}

}  // namespace
}  // namespace pg::server
