// The player command grammar (spec section 3): number forms, multiple commands, the say quirks and
// the syntax errors the real server answers with (error illegal_command_form), cf. session-v19.log.
#include <gtest/gtest.h>

#include <vector>

#include "server/core/command_parser.h"

namespace pg::server {
namespace {

struct Parsed {
  bool ok = false;
  std::vector<PlayerCommand> commands;
};

Parsed parse(std::string_view text) {
  Parsed p;
  p.ok = parsePlayerCommands(text, [&](const PlayerCommand& c) { p.commands.push_back(c); });
  return p;
}

TEST(CommandParser, AcceptsTheNumberForms) {
  for (const char* text : {"(turn 10)", "(turn -3.5)", "(turn .5)", "(turn 1e2)", "(turn +4)", "(turn -0)",
                           "(turn 2.5E-1)", "(turn -.5e1)"}) {
    const Parsed p = parse(text);
    ASSERT_TRUE(p.ok) << text;
    ASSERT_EQ(p.commands.size(), 1u);
  }
  EXPECT_DOUBLE_EQ(parse("(turn 1e2)").commands[0].a, 100.0);
  EXPECT_DOUBLE_EQ(parse("(turn -.5e1)").commands[0].a, -5.0);
  EXPECT_DOUBLE_EQ(parse("(turn .5)").commands[0].a, 0.5);
}

TEST(CommandParser, RejectsMalformedCommandsAsTheRealServerDoes) {
  // Each of these got (error illegal_command_form) in session-v19.log.
  for (const char* text : {"(dash)", "(kick 100)", "(foo 1)", "(turn 30", "(dash 100 0 0)", "(turn abc)", "(dash 5.)",
                           "(change_view foo)", "", "   ", "(turn 1e)", "turn 30", "(turn 30)x"}) {
    EXPECT_FALSE(parse(text).ok) << "'" << text << "'";
  }
}

TEST(CommandParser, ExecutesCommandsBeforeAnErrorInOrder) {
  const Parsed p = parse("(turn_neck 0)(turn 0)(foo)(turn_neck 10)");
  EXPECT_FALSE(p.ok);
  ASSERT_EQ(p.commands.size(), 2u);
  EXPECT_EQ(p.commands[0].kind, CommandKind::TurnNeck);
  EXPECT_EQ(p.commands[1].kind, CommandKind::Turn);
  // A stray closing parenthesis after a complete command: the command counts, then the error.
  const Parsed q = parse("(turn 30))");
  EXPECT_FALSE(q.ok);
  EXPECT_EQ(q.commands.size(), 1u);
}

TEST(CommandParser, SeveralCommandsPerDatagramAndTrailingNul) {
  const Parsed p = parse(std::string_view("(dash 100 45)(turn_neck -30) (done)\0", 36));
  ASSERT_TRUE(p.ok);
  ASSERT_EQ(p.commands.size(), 3u);
  EXPECT_EQ(p.commands[0].kind, CommandKind::Dash);
  EXPECT_TRUE(p.commands[0].has_b);
  EXPECT_DOUBLE_EQ(p.commands[0].b, 45.0);
  EXPECT_EQ(p.commands[2].kind, CommandKind::Done);
}

TEST(CommandParser, SplitDashLegsInEitherOrderOrAlone) {
  const Parsed p = parse("(dash (r 50 10) (l 100 0))");
  ASSERT_TRUE(p.ok);
  ASSERT_EQ(p.commands.size(), 2u);
  EXPECT_EQ(p.commands[0].kind, CommandKind::DashRightLeg);
  EXPECT_EQ(p.commands[1].kind, CommandKind::DashLeftLeg);
  EXPECT_TRUE(parse("(dash (l 100 0))").ok);
  EXPECT_FALSE(parse("(dash (l 100))").ok);
  EXPECT_FALSE(parse("(dash (l 1 2) (l 1 2))").ok);
}

TEST(CommandParser, SayQuotedAndUnquoted) {
  Parsed p = parse("(say \"hello world\")(done)");
  ASSERT_TRUE(p.ok);
  ASSERT_EQ(p.commands.size(), 2u);
  EXPECT_EQ(p.commands[0].text, "hello world");
  // The unquoted form runs to the last ')' of the say alphabet, swallowing what follows.
  p = parse("(say hi)(done)");
  ASSERT_TRUE(p.ok);
  ASSERT_EQ(p.commands.size(), 1u);
  EXPECT_EQ(p.commands[0].text, "hi)(done");
  EXPECT_FALSE(parse("(say \"bad!char\")").ok);
  EXPECT_FALSE(parse("(say \"\")").ok);
}

TEST(CommandParser, ViewFocusPointAttentionEarTackleClang) {
  Parsed p = parse("(change_view wide low)(change_view narrow)(change_focus 5 10)(pointto 10 30)(pointto off)");
  ASSERT_TRUE(p.ok);
  ASSERT_EQ(p.commands.size(), 5u);
  EXPECT_EQ(p.commands[0].view_width, 2);
  EXPECT_EQ(p.commands[0].quality, ViewQuality::Low);
  EXPECT_EQ(p.commands[1].quality, ViewQuality::Unspecified);
  EXPECT_EQ(p.commands[4].kind, CommandKind::PointToOff);
  p = parse("(attentionto our 2)(attentionto Beta 3)(attentionto off)(ear (off opp))(ear (on Beta p))(ear (on))");
  ASSERT_TRUE(p.ok);
  ASSERT_EQ(p.commands.size(), 6u);
  EXPECT_EQ(p.commands[0].team, TeamRef::Our);
  EXPECT_EQ(p.commands[1].team, TeamRef::Named);
  EXPECT_EQ(p.commands[1].text, "Beta");
  EXPECT_EQ(p.commands[3].team, TeamRef::Opp);
  EXPECT_FALSE(p.commands[3].flag);
  EXPECT_EQ(p.commands[4].ear_mode, EarMode::Partial);
  EXPECT_FALSE(parse("(attentionto our 2.5)").ok);
  p = parse("(tackle 30)(tackle -20 on)(tackle 0 false)(clang (ver 7 8))(compression 3)");
  ASSERT_TRUE(p.ok);
  ASSERT_EQ(p.commands.size(), 5u);
  EXPECT_FALSE(p.commands[0].has_flag);
  EXPECT_TRUE(p.commands[1].flag);
  EXPECT_TRUE(p.commands[2].has_flag);
  EXPECT_FALSE(p.commands[2].flag);
  EXPECT_EQ(p.commands[3].i, 7);
  EXPECT_EQ(p.commands[3].j, 8);
  EXPECT_FALSE(parse("(tackle 0 maybe)").ok);
  EXPECT_FALSE(parse("(compression 1.5)").ok);
}

TEST(CommandParser, SimpleCommandsAndMoveCatch) {
  const Parsed p = parse("(sense_body)(score)(synch_see)(gaussian_see)(bye)(move -10 5)(catch 45)(long_kick 1 2)");
  ASSERT_TRUE(p.ok);
  ASSERT_EQ(p.commands.size(), 8u);
  EXPECT_EQ(p.commands[5].kind, CommandKind::Move);
  EXPECT_DOUBLE_EQ(p.commands[5].a, -10.0);
  EXPECT_EQ(p.commands[6].kind, CommandKind::Catch);
  EXPECT_FALSE(parse("(sense_body 1)").ok);
  EXPECT_FALSE(parse("(init Alpha)").ok);
}

}  // namespace
}  // namespace pg::server
