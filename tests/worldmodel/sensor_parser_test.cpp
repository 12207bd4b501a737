#include "worldmodel/sensor_parser.h"
#include "worldmodel/world_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <map>
#include <random>
#include <sstream>
#include <string>

#include "fixture_lines.h"
#include "sensor_text.h"

namespace pg {
namespace {

using test::describe;
using test::recvText;

TEST(SensorParser, EveryReceivedMessageOfTheV19SessionParses) {
  const auto lines = test::readLines("session-v19.log");
  ASSERT_GT(lines.size(), 500u);
  SensorParser parser;
  std::map<std::size_t, int> kinds;
  int received = 0;
  for (const auto& line : lines) {
    if (!line.starts_with("recv")) continue;
    ++received;
    const SensorMessage m = parser.parse(recvText(line));
    if (const auto* bad = std::get_if<MalformedMessage>(&m)) ADD_FAILURE() << bad->reason << "\n  in: " << line;
    ++kinds[m.index()];
  }
  EXPECT_EQ(received, 249 + 196 + 13);
  EXPECT_EQ(kinds[1], 81);   // see
  EXPECT_EQ(kinds[2], 146);  // sense_body
  EXPECT_EQ(kinds[7], 36);   // player_type: 18 per player connection
  EXPECT_EQ(kinds[9], 145);  // think
  EXPECT_EQ(kinds[4], 2);    // init replies of the two players
}

TEST(SensorParser, EveryReceivedMessageOfThePhysicsTraceParses) {
  // Player, goalie and trainer traffic, with fullstate (read as an unhandled reply, never malformed).
  SensorParser parser;
  int received = 0, bodies = 0;
  for (auto line : test::readLines("physics-noise-off-raw.log")) {
    if (!line.starts_with("recv")) continue;
    for (std::size_t at; (at = line.find("\\n")) != std::string::npos;) line.replace(at, 2, "\n");
    ++received;
    const SensorMessage m = parser.parse(recvText(line));
    if (const auto* bad = std::get_if<MalformedMessage>(&m)) ADD_FAILURE() << bad->reason << "\n  in: " << line;
    bodies += std::holds_alternative<BodySense>(m) ? 1 : 0;
  }
  EXPECT_GT(received, 2500);
  EXPECT_GT(bodies, 500);
}


TEST(SensorParser, RecycledSeesReadAsFreshOnes) {
  // The player hands each used see back (SensorParser::recycle) and the next one is read into its
  // lists; the result must not depend on what the recycled see held (longer or shorter lists).
  SensorParser recycling, fresh;
  int sees = 0;
  for (const std::string file : {"session-v19.log", "see-samples.log"}) {
    for (const auto& line : test::readLines(file)) {
      const auto at = line.find("(see ");
      if (at == std::string::npos) continue;
      const std::string text = line.substr(at);
      SensorMessage reused = recycling.parse(text);
      const SensorMessage reference = fresh.parse(text);
      ASSERT_EQ(reused.index(), reference.index()) << text;
      if (const auto* see = std::get_if<VisualObservation>(&reference)) {
        EXPECT_EQ(describe(std::get<VisualObservation>(reused)), describe(*see));
        ++sees;
      }
      recycling.recycle(std::move(reused));
    }
  }
  EXPECT_GT(sees, 80);
}

TEST(SensorParser, ReadsInitAndParameters) {
  SensorParser parser;
  const auto init = std::get<InitReply>(parser.parse("(init r 7 before_kick_off)"));
  EXPECT_EQ(init.side, Side::Right);
  EXPECT_EQ(init.unum, 7);
  EXPECT_EQ(init.play_mode, PlayMode::BeforeKickOff);
  const auto re = std::get<InitReply>(parser.parse("(reconnect l play_on)"));
  EXPECT_TRUE(re.reconnect);
  EXPECT_EQ(re.play_mode, PlayMode::PlayOn);

  for (const auto& line : test::readLines("session-v19.log")) {
    if (!line.starts_with("recv ")) continue;
    const std::string text = recvText(line);
    if (text.starts_with("(server_param")) {
      const auto sp = std::get<ServerParamMessage>(parser.parse(text)).params;
      EXPECT_DOUBLE_EQ(sp.ball_decay, 0.94);
      EXPECT_TRUE(sp.synch_mode);
    }
    if (text.starts_with("(player_type (id 0)")) {
      const auto t = std::get<PlayerTypeMessage>(parser.parse(text)).type;
      EXPECT_EQ(t.id, 0);
      EXPECT_DOUBLE_EQ(t.player_decay, 0.4);
      EXPECT_DOUBLE_EQ(t.kickable_margin, 0.7);
    }
  }
  const auto mate = std::get<ChangePlayerType>(parser.parse("(change_player_type 3 5)"));
  EXPECT_EQ(mate.unum, 3);
  EXPECT_EQ(mate.type, 5);
  EXPECT_FALSE(std::get<ChangePlayerType>(parser.parse("(change_player_type 4)")).type.has_value());
}

TEST(SensorParser, ReadsSeeObjects) {
  SensorParser parser;
  const auto see = std::get<VisualObservation>(parser.parse(
      "(see 12 ((f c t) 4.3 45 0 0) ((f r t) 55.7 3) ((g r) 20 -3) ((b) 8.8 1 -0 -0.3) ((p \"Beta\" 1 goalie) 6 0 0.2 "
      "-1 30 60 k) ((p \"Beta\") 39.8 -70) ((p) 50 10) ((P) 3 180) ((B) 2 170) ((F) 1 -170) ((l r) 60.9 -87))"));
  EXPECT_EQ(see.time, 12);
  ASSERT_EQ(see.landmarks.size(), 3u);
  EXPECT_EQ(see.landmarks[0].index, 1);  // (f c t) is second in emission order
  EXPECT_DOUBLE_EQ(*see.landmarks[0].dist_chg, 0.0);
  EXPECT_FALSE(see.landmarks[1].dist_chg.has_value());
  ASSERT_TRUE(see.ball.has_value());  // the (B) form replaces (b) when both appear; the last one wins
  EXPECT_TRUE(see.ball->close_form);
  ASSERT_EQ(see.players.size(), 4u);
  const SeenPlayer& beta1 = see.players[0];
  EXPECT_EQ(beta1.team, "Beta");
  EXPECT_EQ(beta1.unum, 1);
  EXPECT_TRUE(beta1.goalie);
  EXPECT_TRUE(beta1.kicked);
  EXPECT_DOUBLE_EQ(*beta1.body_dir, 30.0);
  EXPECT_DOUBLE_EQ(*beta1.head_dir, 60.0);
  EXPECT_EQ(see.players[1].unum, 0);
  EXPECT_TRUE(see.players[2].team.empty());
  EXPECT_TRUE(see.players[3].close_form);
  ASSERT_EQ(see.close_landmarks.size(), 1u);
  ASSERT_EQ(see.lines.size(), 1u);
  EXPECT_EQ(see.lines[0].index, 1);
  EXPECT_DOUBLE_EQ(see.lines[0].dir, -87.0);
}

TEST(SensorParser, ReadsSenseBody) {
  SensorParser parser;
  const auto body = std::get<BodySense>(parser.parse(
      "(sense_body 38 (view_mode high wide) (stamina 7950 0.88063 130550) (speed 0.35 -90) (head_angle 90) "
      "(kick 1) (dash 2) (turn 3) (say 1) (turn_neck 4) (catch 5) (move 6) (change_view 7) (change_focus 0) (arm "
      "(movable 0) (expires 0) (target 0 0) (count 0)) (focus (target l 3) (count 1)) (tackle (expires 9) (count 1)) "
      "(collision (ball) (post)) (foul (charged 0) (card yellow)) (focus_point 0 0))"));
  EXPECT_EQ(body.time, 38);
  EXPECT_EQ(body.view_width, ViewWidth::Wide);
  EXPECT_DOUBLE_EQ(body.stamina, 7950);
  EXPECT_DOUBLE_EQ(body.effort, 0.88063);
  EXPECT_DOUBLE_EQ(body.capacity, 130550);
  EXPECT_DOUBLE_EQ(body.speed, 0.35);
  EXPECT_DOUBLE_EQ(body.speed_dir, -90);
  EXPECT_DOUBLE_EQ(body.head_angle, 90);
  EXPECT_EQ(body.kick_count, 1);
  EXPECT_EQ(body.dash_count, 2);
  EXPECT_EQ(body.turn_count, 3);
  EXPECT_EQ(body.turn_neck_count, 4);
  EXPECT_EQ(body.catch_count, 5);
  EXPECT_EQ(body.move_count, 6);
  EXPECT_EQ(body.change_view_count, 7);
  EXPECT_EQ(body.attention_side, Side::Left);
  EXPECT_EQ(body.attention_unum, 3);
  EXPECT_EQ(body.tackle_expires, 9);
  EXPECT_TRUE(body.collided_ball);
  EXPECT_FALSE(body.collided_player);
  EXPECT_TRUE(body.collided_post);
  EXPECT_EQ(body.card, Card::Yellow);
}

TEST(SensorParser, ReadsHearForms) {
  SensorParser parser;
  auto h = std::get<HearMessage>(parser.parse("(hear 233 0 our 2 \"hello\")"));
  EXPECT_EQ(h.sender, HearSender::Teammate);
  EXPECT_EQ(h.unum, 2);
  EXPECT_EQ(h.text, "hello");
  h = std::get<HearMessage>(parser.parse("(hear 233 108 opp \"hel lo\")"));
  EXPECT_EQ(h.sender, HearSender::Opponent);
  EXPECT_DOUBLE_EQ(h.dir, 108);
  EXPECT_EQ(h.text, "hel lo");
  h = std::get<HearMessage>(parser.parse("(hear 233 self \"hello\")"));
  EXPECT_EQ(h.sender, HearSender::Self);
  h = std::get<HearMessage>(parser.parse("(hear 0 referee kick_off_l)"));
  EXPECT_EQ(h.sender, HearSender::Referee);
  EXPECT_EQ(h.referee.play_mode, PlayMode::KickOffLeft);
  h = std::get<HearMessage>(parser.parse("(hear 50 referee goal_r_2)"));
  EXPECT_EQ(h.referee.goal_side, Side::Right);
  EXPECT_EQ(h.referee.goal_count, 2);
  EXPECT_EQ(h.referee.play_mode, PlayMode::GoalRight);
  h = std::get<HearMessage>(parser.parse("(hear 50 referee yellow_card_l_4)"));
  EXPECT_EQ(h.referee.card, Card::Yellow);
  EXPECT_EQ(h.referee.card_unum, 4);
  EXPECT_FALSE(h.referee.play_mode.has_value());
  h = std::get<HearMessage>(parser.parse("(hear 50 our 3)"));
  EXPECT_TRUE(h.partial);
  EXPECT_EQ(h.unum, 3);
}

TEST(SensorParser, EveryRefereeMessageOfTheRefereeSequenceDecodes) {
  SensorParser parser;
  int referee = 0;
  for (const auto& line : test::readLines("referee-sequence.log")) {
    const auto at = line.find("(hear ");
    if (at == std::string::npos || line.starts_with("#")) continue;
    const SensorMessage m = parser.parse(line.substr(at));
    const auto* hear = std::get_if<HearMessage>(&m);
    ASSERT_NE(hear, nullptr) << line;
    if (hear->sender != HearSender::Referee) continue;
    ++referee;
    const bool known = hear->referee.play_mode || hear->text == "half_time" || hear->text == "time_up" ||
                       hear->text.starts_with("goalie_catch") || hear->text.starts_with("foul_");
    EXPECT_TRUE(known) << hear->text;
  }
  EXPECT_GT(referee, 10);
}

TEST(SensorParser, MalformedInputGivesAnErrorNotACrash) {
  SensorParser parser;
  const char* bad[] = {"", "(", ")", "(see", "(see x)", "(see 1 ((f q z) 1 2))", "(see 1 ((b) a b))",
                       "(sense_body 1 (stamina x))", "(sense_body)", "(hear)", "(hear 1 2 neither)",
                       "(init x 1 play_on)", "(init l 99 play_on)", "(init l 1 no_such_mode)", "((a) b)",
                       "(server_param (ball_decay x))", "(player_type (foo 1))", "(see 1 ((p \"A\" 40) 1 2))",
                       "(see 1 ((p \"A\" 4) 1 2 3 4 5))", "(change_player_type x)", "\"str\""};
  for (const char* text : bad)
    EXPECT_TRUE(std::holds_alternative<MalformedMessage>(parser.parse(text))) << text;
  // The parser is still usable afterwards.
  EXPECT_TRUE(std::holds_alternative<ThinkMessage>(parser.parse(std::string("(think)\0", 8))));
}

}  // namespace
}  // namespace pg

namespace pg {
namespace {

// Damaged copies of every captured message (characters dropped, swapped in, cut off) must give either a
// message or a MalformedMessage, and the world model must take whatever parses without crashing.
TEST(SensorParser, MutatedMessagesNeverCrashTheParserOrTheModel) {
  std::mt19937 rng(20261212);
  SensorParser parser;
  WorldModel wm("Alpha");
  const char noise[] = "() \"-.0123456789e+abcfglrpbtkBFGP";
  int malformed = 0, total = 0;
  for (const auto& line : test::readLines("session-v19.log")) {
    if (!line.starts_with("recv")) continue;
    const std::string text = recvText(line);
    for (int round = 0; round < 6; ++round) {
      std::string damaged = text;
      const int edits = 1 + static_cast<int>(rng() % 4);
      for (int e = 0; e < edits && !damaged.empty(); ++e) {
        const std::size_t at = rng() % damaged.size();
        switch (rng() % 3) {
          case 0: damaged.erase(at, 1); break;
          case 1: damaged[at] = noise[rng() % (sizeof noise - 1)]; break;
          default: damaged.resize(at); break;
        }
      }
      const SensorMessage m = parser.parse(damaged);
      ++total;
      malformed += std::holds_alternative<MalformedMessage>(m) ? 1 : 0;
      wm.apply(m);
    }
  }
  EXPECT_GT(total, 2000);
  EXPECT_GT(malformed, total / 4);  // most damage is detected
  EXPECT_TRUE(std::isfinite(wm.self().pos.x()) && std::isfinite(wm.ball().pos.x()));
}

}  // namespace
}  // namespace pg