#include <gtest/gtest.h>

#include <string>

#include "formations/formation.h"

namespace pg {
namespace {

const std::string kRoles =
    "role keeper goalkeeper 0.1 0.1 -50 -44 yes\n"
    "role back defender 0.5 0.25 -44 5 yes\n"
    "role mid midfielder 0.5 0.4 -30 30 no\n"
    "role fwd forward 0.6 0.3 -10 42 no\n";

std::string formationText(const std::string& name, double forward_x = -1.0) {
  std::string t = "formation " + name + "\n";
  t += "player 1 keeper -50 0\n";
  for (int u = 2; u <= 5; ++u) t += "player " + std::to_string(u) + " back -35 " + std::to_string(u * 4 - 14) + "\n";
  for (int u = 6; u <= 9; ++u) t += "player " + std::to_string(u) + " mid -15 " + std::to_string(u * 4 - 30) + "\n";
  t += "player 10 fwd " + std::to_string(forward_x) + " -5\nplayer 11 fwd -2 5\n";
  return t;
}

std::string errorOf(const FormationLoadResult& r) {
  const auto* e = std::get_if<FormationLoadError>(&r);
  return e ? e->message : std::string();
}

TEST(FormationsFile, ProjectFileLoadsWithFourMidfieldersIncludingEight) {
  const auto result = loadFormations(std::string(PASSGRAD_SOURCE_DIR) + "/conf/formations.conf");
  ASSERT_TRUE(std::holds_alternative<FormationSet>(result)) << errorOf(result);
  const auto& set = std::get<FormationSet>(result);
  int midfielders = 0;
  for (int u = 1; u <= kTeamSize; ++u) midfielders += set.roleOf(u).kind == RoleKind::Midfielder ? 1 : 0;
  EXPECT_EQ(midfielders, 4);
  EXPECT_EQ(set.roleOf(8).kind, RoleKind::Midfielder);
  EXPECT_EQ(set.roleOf(1).kind, RoleKind::Goalkeeper);
  for (int u = 1; u <= kTeamSize; ++u) EXPECT_LE(set.kickOff().home[u - 1].x(), 0.0) << "player " << u;
}

TEST(FormationsFile, ParsesPositionsAndRoles) {
  const auto result = parseFormations(kRoles + formationText("kick_off") + formationText("play", 3.5), "t");
  ASSERT_TRUE(std::holds_alternative<FormationSet>(result)) << errorOf(result);
  const auto& set = std::get<FormationSet>(result);
  EXPECT_DOUBLE_EQ(set.play().home[9].x(), 3.5);
  EXPECT_DOUBLE_EQ(set.kickOff().home[9].x(), -1.0);
  EXPECT_EQ(set.roleOf(7).name, "mid");
  EXPECT_DOUBLE_EQ(set.roleOf(10).attraction.x(), 0.6);
  EXPECT_TRUE(set.roleOf(3).behind_ball);
  EXPECT_FALSE(set.roleOf(11).behind_ball);
}

TEST(FormationsFile, MissingFileIsAnError) {
  EXPECT_NE(errorOf(loadFormations("/nonexistent/formations.conf")).find("cannot open"), std::string::npos);
}

TEST(FormationsFile, ErrorsNameTheLine) {
  // Line 5 carries a bad kind.
  std::string text = kRoles + "role extra striker 0 0 0 0 no\n" + formationText("kick_off") + formationText("play");
  EXPECT_EQ(errorOf(parseFormations(text, "f.conf")).rfind("f.conf:5: unknown role kind 'striker'", 0), 0u)
      << errorOf(parseFormations(text, "f.conf"));

  // A bad number on line 7 (second player line of kick_off).
  text = kRoles + "formation kick_off\nplayer 1 keeper -50 zero\n";
  EXPECT_EQ(errorOf(parseFormations(text, "f")).rfind("f:6:", 0), 0u) << errorOf(parseFormations(text, "f"));

  text = kRoles + "formation kick_off\nplayer 12 keeper -50 0\n";
  EXPECT_NE(errorOf(parseFormations(text, "f")).find("f:6: uniform number must be 1..11"), std::string::npos);

  text = kRoles + "formation kick_off\nplayer 2 nobody -50 0\n";
  EXPECT_NE(errorOf(parseFormations(text, "f")).find("f:6: unknown role 'nobody'"), std::string::npos);

  text = kRoles + "formation kick_off\nplayer 2 back 10 0\n";
  EXPECT_NE(errorOf(parseFormations(text, "f")).find("f:6: kick-off positions must be in our half"),
            std::string::npos);

  text = kRoles + "bogus line\n";
  EXPECT_NE(errorOf(parseFormations(text, "f")).find("f:5: unknown keyword 'bogus'"), std::string::npos);

  text = "player 1 keeper 0 0\n";
  EXPECT_NE(errorOf(parseFormations(text, "f")).find("f:1: player line before"), std::string::npos);

  text = kRoles + "role back defender 0 0 0 0 no\n";
  EXPECT_NE(errorOf(parseFormations(text, "f")).find("f:5: role 'back' defined twice"), std::string::npos);

  text = kRoles + "role r defender 0 0 5 -5 no\n";
  EXPECT_NE(errorOf(parseFormations(text, "f")).find("f:5: role 'r': MIN_X is greater"), std::string::npos);
}

TEST(FormationsFile, IncompleteFormationsAreErrors) {
  // No play formation at all.
  std::string text = kRoles + formationText("kick_off");
  EXPECT_NE(errorOf(parseFormations(text, "f")).find("missing formation 'play'"), std::string::npos);

  // Player 11 missing from the play formation, reported at the formation's line.
  std::string play = formationText("play");
  play = play.substr(0, play.rfind("player 11"));
  text = kRoles + formationText("kick_off") + play;
  const int play_line = 5 + 12;
  EXPECT_NE(errorOf(parseFormations(text, "f")).find("f:" + std::to_string(play_line) + ": formation 'play' has no player 11"),
            std::string::npos)
      << errorOf(parseFormations(text, "f"));

  // A duplicated uniform number.
  text = kRoles + formationText("kick_off") + formationText("play") ;
  text = kRoles + "formation play\nplayer 3 back -30 0\nplayer 3 back -30 1\n";
  EXPECT_NE(errorOf(parseFormations(text, "f")).find("f:7: player 3 listed twice"), std::string::npos);
}

TEST(FormationsFile, GoalkeeperMustBeNumberOne) {
  std::string play = formationText("play");
  play.replace(play.find("player 1 keeper"), 15, "player 1 back  ");
  const auto msg = errorOf(parseFormations(kRoles + formationText("kick_off") + play, "f"));
  EXPECT_NE(msg.find("player 1 of formation 'play' must be a goalkeeper"), std::string::npos) << msg;
}

}  // namespace
}  // namespace pg
