// What the coaches' see_global, look and hear show of players (coach_visual.h): the flags after a
// player's angles by coach version (rcssserver's SerializerCoachStdv13/v14 and the look sender one
// family behind), and the fixed team names an online coach is shown for the other team.
#include <gtest/gtest.h>

#include <regex>

#include "server/sensors/coach_visual.h"

namespace pg::server {
namespace {

struct Scene {
  ServerParam sp;
  WorldState world;
  Scene() {
    world.game.team_names = {"Alpha", "Beta"};
    for (int i = 0; i < kMaxPlayers; ++i) world.players[static_cast<std::size_t>(i)].id = PlayerId::fromIndex(i);
  }
  PlayerState& add(PlayerId id, Vec2 pos) {
    PlayerState& p = world.player(id);
    p.connected = p.enabled = true;
    p.pos = pos;
    return p;
  }
  std::string seeGlobal(double version, std::optional<Side> viewer = std::nullopt) const {
    MessageBuffer out;
    buildSeeGlobal(world, sp, out, version, viewer);
    return out.str();
  }
  std::string look(double version, std::optional<Side> viewer = std::nullopt) const {
    MessageBuffer out;
    buildCoachLook(world, sp, out, version, viewer);
    return out.str();
  }
};

// The text of player `name`'s entry, from its name to its closing parenthesis (without both).
std::string entry(const std::string& msg, const std::string& name) {
  const auto at = msg.find(name);
  if (at == std::string::npos) return "<absent>";
  const auto from = at + name.size();
  return msg.substr(from, msg.find(')', from) - from);
}

const PlayerId kL1{Side::Left, 1}, kL2{Side::Left, 2}, kR1{Side::Right, 1};

TEST(CoachVisual, Version14AddsFoulAndCardsAfterTheAngles) {
  Scene s;
  s.add(kL1, {1.0, 2.0}).foul_charged_cycles = 3;
  s.add(kL2, {3.0, 4.0}).card = Card::Yellow;
  PlayerState& r1 = s.add(kR1, {5.0, 6.0});
  r1.foul_charged_cycles = 2;
  r1.card = Card::Red;  // rcssserver disables a red-carded player, but the mark is the serializer's
  EXPECT_EQ(entry(s.seeGlobal(14), "(p \"Alpha\" 1)"), " 1 2 0 0 0 0 f");
  EXPECT_EQ(entry(s.seeGlobal(14), "(p \"Alpha\" 2)"), " 3 4 0 0 0 0 y");
  EXPECT_EQ(entry(s.seeGlobal(19), "(p \"Beta\" 1)"), " 5 6 0 0 0 0 f r");
  // v13 and v8 know none of these marks.
  for (double v : {8.0, 13.0}) {
    EXPECT_EQ(entry(s.seeGlobal(v), "(p \"Alpha\" 1)"), " 1 2 0 0 0 0") << v;
    EXPECT_EQ(entry(s.seeGlobal(v), "(p \"Beta\" 1)"), " 5 6 0 0 0 0") << v;
  }
}

TEST(CoachVisual, TackleAndKickComeBeforeTheFoulAndTheCardFollowsThem) {
  Scene s;
  PlayerState& p = s.add(kL1, {0.0, 0.0});
  p.foul_charged_cycles = 4;
  p.card = Card::Yellow;
  p.tackle_cycles = 5;
  p.slots.kick_cycles = 0;
  EXPECT_EQ(entry(s.seeGlobal(19), "(p \"Alpha\" 1)"), " 0 0 0 0 0 0 t y");
  p.tackle_cycles = 0;
  EXPECT_EQ(entry(s.seeGlobal(19), "(p \"Alpha\" 1)"), " 0 0 0 0 0 0 k y");
  EXPECT_EQ(entry(s.seeGlobal(13), "(p \"Alpha\" 1)"), " 0 0 0 0 0 0 k");
  p.slots.kick_cycles = -1;
  EXPECT_EQ(entry(s.seeGlobal(19), "(p \"Alpha\" 1)"), " 0 0 0 0 0 0 f y");
}

// rcssserver's v14 serializer with a pointing direction has no foul branch: a pointing player that
// is foul-charged shows its card but no " f".
TEST(CoachVisual, APointingPlayerShowsNoFoulMarkButItsCard) {
  Scene s;
  PlayerState& p = s.add(kL1, {0.0, 0.0});
  p.arm.target = {0.0, 10.0};
  p.arm.timer = 0;
  p.foul_charged_cycles = 4;
  p.card = Card::Yellow;
  EXPECT_EQ(entry(s.seeGlobal(19), "(p \"Alpha\" 1)"), " 0 0 0 0 0 0 90 y");
  EXPECT_EQ(entry(s.seeGlobal(13), "(p \"Alpha\" 1)"), " 0 0 0 0 0 0 90");
  p.arm.timer = 1 << 20;
  EXPECT_EQ(entry(s.seeGlobal(19), "(p \"Alpha\" 1)"), " 0 0 0 0 0 0 f y");
}

// The look answer kept the v13 form in every later version: pointing and " t", no other mark.
TEST(CoachVisual, LookHasNoFoulOrCardMarks) {
  Scene s;
  PlayerState& p = s.add(kL1, {0.0, 0.0});
  p.foul_charged_cycles = 4;
  p.card = Card::Yellow;
  p.slots.kick_cycles = 0;
  EXPECT_EQ(entry(s.look(19), "(p \"Alpha\" 1)"), " 0 0 0 0 0 0");
  p.tackle_cycles = 3;
  EXPECT_EQ(entry(s.look(19), "(p \"Alpha\" 1)"), " 0 0 0 0 0 0 t");
}

TEST(CoachVisual, AnOnlineCoachSeesTheOtherTeamUnderItsFixedName) {
  Scene s;
  s.sp.fixed_teamname_l = "Anon_L";
  s.sp.fixed_teamname_r = "Anon_R";
  s.add(kL1, {0.0, 0.0}).goalie = true;
  s.add(kR1, {1.0, 0.0});
  const std::string left = s.seeGlobal(19, Side::Left), right = s.seeGlobal(19, Side::Right);
  EXPECT_NE(left.find("((p \"Alpha\" 1 goalie) "), std::string::npos) << left;
  EXPECT_NE(left.find("((p \"Anon_R\" 1) "), std::string::npos) << left;
  EXPECT_NE(right.find("((p \"Anon_L\" 1 goalie) "), std::string::npos) << right;
  EXPECT_NE(right.find("((p \"Beta\" 1) "), std::string::npos) << right;
  // The trainer (no side) sees the real names.
  const std::string trainer = s.seeGlobal(19);
  EXPECT_NE(trainer.find("((p \"Alpha\" 1 goalie) "), std::string::npos) << trainer;
  EXPECT_NE(trainer.find("((p \"Beta\" 1) "), std::string::npos) << trainer;
  // Before v7 the long names, without quotes; the look alike.
  EXPECT_NE(s.seeGlobal(5, Side::Left).find("((player Anon_R 1) "), std::string::npos);
  EXPECT_NE(s.look(5, Side::Left).find("((player Anon_R 1) "), std::string::npos);
  EXPECT_NE(s.look(19, Side::Right).find("((p \"Anon_L\" 1 goalie) "), std::string::npos);
  // Only the side that has a fixed name is hidden.
  s.sp.fixed_teamname_l.clear();
  EXPECT_NE(s.seeGlobal(19, Side::Right).find("((p \"Alpha\" 1 goalie) "), std::string::npos);
  EXPECT_EQ(shownTeamName(s.world, s.sp, Side::Right, Side::Left), "Anon_R");
  EXPECT_EQ(shownTeamName(s.world, s.sp, Side::Right, Side::Right), "Beta");
  EXPECT_EQ(shownTeamName(s.world, s.sp, Side::Left, Side::Right), "Alpha");
}

TEST(CoachVisual, AnOnlineCoachHearsTheOtherTeamsSayUnderItsFixedName) {
  Scene s;
  s.sp.fixed_teamname_r = "Anon_R";
  s.add(kR1, {1.0, 0.0});
  const SayMessage say{kR1, {1.0, 0.0}, "go", 7};
  const auto heard = [&](double version, std::optional<Side> viewer) {
    MessageBuffer out;
    buildCoachHearOfSay(s.world, s.sp, say, out, version, viewer);
    return out.str();
  };
  EXPECT_EQ(heard(19, Side::Left), "(hear 7 (p \"Anon_R\" 1) \"go\")");
  EXPECT_EQ(heard(19, Side::Right), "(hear 7 (p \"Beta\" 1) \"go\")");
  EXPECT_EQ(heard(5, Side::Left), "(hear 7 (player Anon_R 1) go)");
  EXPECT_EQ(heard(19, std::nullopt), "(hear 7 (p \"Beta\" 1) \"go\")");
}

}  // namespace
}  // namespace pg::server
