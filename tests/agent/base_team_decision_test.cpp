// The base-team settings of the profiles as the decision applies them (hand-built situations).
#include <gtest/gtest.h>

#include "agent/decision.h"
#include "decision_test_support.h"
#include "formations/strategic_position.h"

namespace pg {
namespace {

using test::mate;
using test::playOn;

FormationSet uvaFormations() {
  auto r = loadFormations(std::string(PASSGRAD_SOURCE_DIR) + "/conf/formations-uva2003.conf");
  if (const auto* e = std::get_if<FormationLoadError>(&r)) ADD_FAILURE() << e->message;
  return std::get<FormationSet>(std::move(r));
}

struct BaseTeamDecision : ::testing::Test {
  FormationSet formations = test::projectFormations();
  test::ScriptedPassSelector passes{PassDecision{false, 10, Vec2(20.0, 5.0)}};
  std::mt19937_64 rng{42};
  Intent run(const Situation& s, const DecisionSettings& settings) {
    DecisionContext c{formations, passes, rng, settings};
    return decide(s, c);
  }
};

// uva2003: deMeer5_goalie catches whatever is catchable, a teammate's pass too (the server then calls
// a back pass); passgrad kicks such a ball away.
TEST_F(BaseTeamDecision, TheGoalieCatchesATeammatesPassOnlyWhenTheProfileSaysSo) {
  Situation s = playOn(1, Vec2(-50.0, 0.0), Vec2(-49.5, 0.5));
  s.ball_catchable = true;
  s.ball_kickable = true;
  s.ball_last_touched_by_us = true;
  DecisionSettings uva;
  uva.goalie_catches_teammates_ball = true;
  EXPECT_TRUE(std::holds_alternative<intent::Catch>(run(s, uva)));
  EXPECT_TRUE(std::holds_alternative<intent::Clear>(run(s, DecisionSettings{})));
  // Not catchable (outside the reach or the area): neither catches.
  s.ball_catchable = false;
  EXPECT_TRUE(std::holds_alternative<intent::Clear>(run(s, uva)));
}

TEST_F(BaseTeamDecision, FieldPlayersLeaveTheGoalieOutOfThePassOptions) {
  Situation s = playOn(8, Vec2(0.0, 0.0), Vec2(0.3, 0.0));
  s.ball_kickable = true;
  s.teammates = {mate(1, Vec2(-48.0, 0.0), -1, true), mate(7, Vec2(-5.0, 8.0)), mate(10, Vec2(18.0, 7.0))};
  DecisionSettings field_players;
  field_players.pass_to_goalie = false;
  run(s, field_players);
  EXPECT_EQ(passes.last_teammates, 2u);
  run(s, DecisionSettings{});
  EXPECT_EQ(passes.last_teammates, 3u);
  // A goalie whose flag was not seen is still number 1.
  s.teammates[0].goalie = false;
  EXPECT_EQ(passOptionsOf(s, field_players).teammates.size(), 2u);
  for (const KnownPlayer& m : passOptionsOf(s, field_players).teammates) EXPECT_NE(m.unum, 1);
}

TEST_F(BaseTeamDecision, UniformChoiceAmongFieldPlayersNeverPicksTheGoalie) {
  Situation s = playOn(8, Vec2(0.0, 0.0), Vec2(0.3, 0.0));
  s.teammates = {mate(1, Vec2(-48.0, 0.0), -1, true), mate(7, Vec2(-5.0, 8.0))};
  DecisionSettings field_players;
  field_players.pass_to_goalie = false;
  UniformPassSelector uniform;
  int dribbles = 0, to_seven = 0;
  for (int i = 0; i < 200; ++i) {
    const PassDecision d = uniform.choose(passOptionsOf(s, field_players), rng);
    ASSERT_NE(d.receiver_unum, 1);
    (d.dribble ? dribbles : to_seven)++;
  }
  EXPECT_GT(dribbles, 60);
  EXPECT_GT(to_seven, 60);
}

TEST_F(BaseTeamDecision, UvaFormationsAreUvasFtDefensiveAndFtInitial) {
  const FormationSet uva = uvaFormations();
  const auto& play = uva.play().home;
  const std::array<Vec2, 11> expected = {Vec2(-45, 0), Vec2(-12, 21), Vec2(-14, 5),  Vec2(-14, -5),
                                         Vec2(-12, -21), Vec2(1, 24), Vec2(-5, 8),   Vec2(-5, -8),
                                         Vec2(1, -24),  Vec2(18, 7),  Vec2(18, -7)};
  for (int u = 1; u <= 11; ++u) EXPECT_EQ(play[u - 1], expected[u - 1]) << "player " << u;
  for (int u : {6, 7, 8, 9}) EXPECT_EQ(uva.roleOf(u).kind, RoleKind::Midfielder);
  for (int u : {10, 11}) EXPECT_EQ(uva.roleOf(u).kind, RoleKind::Forward);
  EXPECT_EQ(uva.roleOf(1).kind, RoleKind::Goalkeeper);
  EXPECT_EQ(kickOffTaker(uva), 9);  // UvA's deMeer5: "9 takes kick"
  // Central midfielder 7: home (-5, 8) + (0.6, 0.3) * ball, x in [-30, 42].
  const Vec2 p = strategicPosition(uva.play(), uva, 7, Vec2(10.0, 10.0), 52.0);
  EXPECT_NEAR(p.x(), 1.0, 1e-9);
  EXPECT_NEAR(p.y(), 11.0, 1e-9);
  // A central defender stays behind the ball and below its max x of 0.
  EXPECT_LE(strategicPosition(uva.play(), uva, 3, Vec2(40.0, 0.0), 52.0).x(), 0.0);
  EXPECT_LE(strategicPosition(uva.play(), uva, 3, Vec2(-30.0, 0.0), 52.0).x(), -30.0);
  // Forwards never drop below x = 10.
  EXPECT_GE(strategicPosition(uva.play(), uva, 10, Vec2(-50.0, 0.0), 52.0).x(), 10.0);
  // They stand 9-14 m further up than passgrad's formation.
  const FormationSet ours = test::projectFormations();
  for (int u : {6, 7, 8, 9, 10, 11}) EXPECT_GE(play[u - 1].x() - ours.play().home[u - 1].x(), 9.0) << u;
}

TEST_F(BaseTeamDecision, PositionsShiftForwardWhileWeHaveTheBall) {
  // Player 7 (passgrad formation: home (-14, -7), attraction 0.55) with the ball at (0, 0).
  Situation s = playOn(7, Vec2(-14.0, -7.0), Vec2(0.0, 0.0));
  s.teammates = {mate(8, Vec2(0.5, 0.0))};     // ours: nearest to the ball
  s.opponents = {mate(5, Vec2(3.0, 0.0)), mate(6, Vec2(30.0, 0.0)), mate(1, Vec2(50.0, 0.0))};
  DecisionSettings shift;
  shift.possession_shift = 5.0;
  const Vec2 plain = strategicPositionOf(s, formations, DecisionSettings{});
  const Vec2 shifted = strategicPositionOf(s, formations, shift);
  EXPECT_NEAR(shifted.x() - plain.x(), 0.55 * 5.0, 1e-9);
  EXPECT_DOUBLE_EQ(shifted.y(), plain.y());
  // Theirs: no shift.
  s.opponents[0].pos = Vec2(0.2, 0.0);
  EXPECT_EQ(strategicPositionOf(s, formations, shift), plain);
  // A set play: no shift either (UvA shifts only in play).
  s.opponents[0].pos = Vec2(3.0, 0.0);
  s.mode = PlayMode::KickInLeft;
  EXPECT_EQ(strategicPositionOf(s, formations, shift), strategicPositionOf(s, formations, DecisionSettings{}));
}

TEST_F(BaseTeamDecision, PlayersBehindTheBallMayGoUpToItWhileWeHaveIt) {
  // Forward 10 (passgrad: home (4, -7), attraction 0.6) with the ball at (8, 0), which is also the
  // offside line: 4 + 0.6 * 8 = 8.8, but the onside margin keeps it at 7.5, unless we have the ball.
  Situation s = playOn(10, Vec2(0.0, -7.0), Vec2(8.0, 0.0));
  s.teammates = {mate(9, Vec2(7.5, 0.0))};
  s.opponents = {mate(2, Vec2(5.0, 0.0)), mate(3, Vec2(2.0, 0.0)), mate(1, Vec2(50.0, 0.0))};
  DecisionSettings raise;
  raise.max_x_to_ball_when_ours = true;
  EXPECT_DOUBLE_EQ(strategicPositionOf(s, formations, DecisionSettings{}).x(), 7.5);
  EXPECT_DOUBLE_EQ(strategicPositionOf(s, formations, raise).x(), 8.0);
  // In front of the ball: no change.
  s.self_pos = Vec2(9.0, -7.0);
  EXPECT_DOUBLE_EQ(strategicPositionOf(s, formations, raise).x(), 7.5);
  // Theirs: no change.
  s.self_pos = Vec2(0.0, -7.0);
  s.opponents[1].pos = Vec2(7.9, 0.3);
  EXPECT_DOUBLE_EQ(strategicPositionOf(s, formations, raise).x(), 7.5);
}

}  // namespace
}  // namespace pg
