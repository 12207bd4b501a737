#include "worldmodel/world_model.h"

#include <gtest/gtest.h>

#include <regex>

#include "fixture_lines.h"
#include "see_samples.h"
#include "worldmodel/sensor_parser.h"

namespace pg {
namespace {

// The subset of client commands the replay needs, read from a `send` line.
CommandSet parseSent(const std::string& text) {
  CommandSet out;
  std::smatch m;
  static const std::regex move_re(R"(\(move (-?[0-9.]+) (-?[0-9.]+)\))"), turn_re(R"(\(turn (-?[0-9.]+)\))"),
      neck_re(R"(\(turn_neck (-?[0-9.]+)\))"), dash_re(R"(\(dash (-?[0-9.]+)(?: (-?[0-9.]+))?\))"),
      kick_re(R"(\(kick (-?[0-9.]+) (-?[0-9.]+)\))");
  if (std::regex_search(text, m, move_re)) out.body = BodyCommand::move(Vec2(std::stod(m[1]), std::stod(m[2])));
  else if (std::regex_search(text, m, turn_re)) out.body = BodyCommand::turn(std::stod(m[1]));
  else if (std::regex_search(text, m, dash_re)) out.body = BodyCommand::dash(std::stod(m[1]), m[2].matched ? std::stod(m[2]) : 0.0);
  else if (std::regex_search(text, m, kick_re)) out.body = BodyCommand::kick(std::stod(m[1]), std::stod(m[2]));
  if (std::regex_search(text, m, neck_re)) out.turn_neck = std::stod(m[1]);
  return out;
}

// Feeds one connection of the captured session (its recv lines and its own send lines) to a model and
// calls `on_see` after every see, with the last move target sent.
template <class OnSee>
void replay(WorldModel& wm, const std::string& recv_tag, const std::string& send_tag, OnSee on_see) {
  SensorParser parser;
  Vec2 pending_move(1000, 1000);
  for (const auto& line : test::readLines("session-v19.log")) {
    if (line.starts_with(send_tag + " ")) {
      const CommandSet sent = parseSent(line.substr(send_tag.size() + 1));
      if (sent.body.kind == BodyCommand::Kind::Move) pending_move = sent.body.target;
      wm.recordCommand(sent);
      continue;
    }
    if (!line.starts_with(recv_tag + " ")) continue;
    const std::string text = line.substr(line.find(' ', recv_tag.size() + 1) + 1);
    const SensorMessage m = parser.parse(text);
    ASSERT_FALSE(std::holds_alternative<MalformedMessage>(m)) << line;
    wm.apply(m);
    if (std::holds_alternative<VisualObservation>(m)) on_see(pending_move);
  }
}

TEST(WorldModel, ReplaysTheV19SessionPlayer) {
  WorldModel wm("Alpha");
  int sees = 0;
  bool checked_first_move = false, checked_centre = false;
  replay(wm, "recv", "send", [&](const Vec2& move) {
    ++sees;
    if (move == Vec2(-20, -10) && !checked_first_move) {
      EXPECT_LT((wm.self().pos - Vec2(-20, -10)).norm(), 0.5);
      checked_first_move = true;
    }
    if (move == Vec2(-0.6, 0) && !checked_centre) {
      EXPECT_LT((wm.self().pos - Vec2(-0.6, 0)).norm(), 0.3);
      checked_centre = true;
    }
  });
  EXPECT_TRUE(checked_first_move);
  EXPECT_TRUE(checked_centre);
  EXPECT_GT(sees, 30);
  EXPECT_EQ(wm.side(), Side::Left);
  EXPECT_EQ(wm.unum(), 1);
  EXPECT_NE(wm.playMode(), PlayMode::BeforeKickOff);
  EXPECT_GT(wm.cycle(), 30);
  EXPECT_GT(wm.ballConfidence(), 0.0);
}

TEST(WorldModel, ReplaysTheV19SessionGoalie) {
  WorldModel wm("Alpha");
  wm.setGoalie(true);
  replay(wm, "recv2", "send2", [&](const Vec2& move) {
    if (move == Vec2(-50, 0)) {
      EXPECT_LT((wm.self().pos - Vec2(-50, 0)).norm(), 0.5);
    }
  });
  EXPECT_EQ(wm.unum(), 2);
  // Player 1 was only seen about 50 m away without a number: one anonymous teammate track.
  ASSERT_EQ(wm.teammates().size(), 1u);
  EXPECT_EQ(wm.teammates()[0]->unum, 0);
  EXPECT_TRUE(wm.opponents().empty());
}

TEST(WorldModel, BallAndPlayersFromSeeSamples) {
  SensorParser parser;
  const auto samples = test::readSeeSamples();
  WorldModel wm("Alpha");
  wm.applyInit({false, Side::Left, 1, PlayMode::BeforeKickOff});
  const auto& s = samples.front();  // self (-10, 0), ball (-5, 3), Beta 1 at (15, 10)
  BodySense body;
  body.head_angle = s.neck;
  wm.applyBodySense(body);
  wm.applySee(std::get<VisualObservation>(parser.parse(s.see)));
  EXPECT_LT((wm.self().pos - Vec2(s.x, s.y)).norm(), 0.3);
  EXPECT_LT((wm.ball().pos - Vec2(s.ball_x, s.ball_y)).norm(), 0.5);
  EXPECT_DOUBLE_EQ(wm.ballConfidence(), 1.0);
  const Player* beta = wm.opponent(1);
  ASSERT_NE(beta, nullptr);
  EXPECT_LT((beta->pos - Vec2(15, 10)).norm(), 2.0);
  ASSERT_TRUE(beta->body.has_value());
  EXPECT_NEAR(angleBetween(*beta->body, AngleDeg(180.0)), 0.0, 2.0);
  EXPECT_EQ(wm.nearestToBall(TeamRelation::Theirs), beta);
}

TEST(WorldModel, RightSideWorksInItsOwnFrame) {
  SensorParser parser;
  WorldModel wm("Beta");
  wm.applyInit({false, Side::Right, 1, PlayMode::BeforeKickOff});
  const auto s = test::readSeeSamples().front();
  wm.applyBodySense(BodySense{});
  wm.applySee(std::get<VisualObservation>(parser.parse(s.see)));
  EXPECT_LT((wm.self().pos - Vec2(-s.x, -s.y)).norm(), 0.3);
  EXPECT_LT((wm.ball().pos - Vec2(-s.ball_x, -s.ball_y)).norm(), 0.5);
}

TEST(WorldModel, RefereeModesAndScore) {
  WorldModel wm("Alpha");
  wm.applyInit({false, Side::Right, 4, PlayMode::BeforeKickOff});
  SensorParser parser;
  wm.apply(parser.parse("(hear 10 referee kick_off_r)"));
  EXPECT_TRUE(wm.isOurSetPlay());
  wm.apply(parser.parse("(hear 12 referee goal_r_1)"));
  EXPECT_EQ(wm.ourScore(), 1);
  EXPECT_EQ(wm.theirScore(), 0);
  EXPECT_TRUE(wm.canMove());
  wm.apply(parser.parse("(hear 40 referee goal_l_3)"));
  EXPECT_EQ(wm.theirScore(), 3);
  wm.apply(parser.parse("(hear 40 referee free_kick_l)"));
  EXPECT_TRUE(wm.isTheirSetPlay());
  wm.apply(parser.parse("(hear 41 7 our 2 \"go\")"));
  ASSERT_TRUE(wm.lastTeammateMessage().has_value());
  EXPECT_EQ(wm.lastTeammateMessage()->unum, 2);
}

TEST(WorldModel, TimeAndStoppage) {
  WorldModel wm("Alpha");
  BodySense b;
  b.time = 0;
  wm.applyBodySense(b);
  wm.applyBodySense(b);
  wm.applyBodySense(b);
  EXPECT_EQ(wm.time().cycle, 0);
  EXPECT_EQ(wm.time().stoppage, 2);
  b.time = 1;
  wm.applyBodySense(b);
  EXPECT_EQ(wm.time(), (GameTime{1, 0}));
}

TEST(WorldModel, PredictsTheBallAndOwnMotionBetweenSights) {
  WorldModel wm("Alpha");
  wm.applyInit({false, Side::Left, 1, PlayMode::PlayOn});
  BodySense b;
  b.time = 1;
  wm.applyBodySense(b);
  // Ball 5 m ahead moving away at 1 m/cycle (relative radial speed 1 - our 0).
  VisualObservation see;
  see.time = 1;
  see.landmarks.push_back({0, 10.0, 0.0, 0.0, 0.0});  // (f c) 10 m ahead: we are at (-10, 0)
  see.lines.push_back({0, 42.5, 90.0});               // (l l)? no: behind; use (l r) straight ahead
  see.lines.back().index = 1;
  see.lines.back().dist = 62.5;
  see.ball = SeenBall{5.0, 0.0, 1.0, 0.0, false};
  wm.applySee(see);
  EXPECT_NEAR(wm.self().pos.x(), -10.0, 1e-6);
  EXPECT_NEAR(wm.ball().pos.x(), -5.0, 1e-6);
  EXPECT_NEAR(wm.ball().vel.x(), 1.0, 1e-9);
  EXPECT_NEAR(wm.ballPositionIn(2).x(), -5.0 + 1.0 + 0.94, 1e-9);
  // Next cycle, no see: the ball moved by its decay model, we moved by our sensed speed.
  b.time = 2;
  b.speed = 0.4;  // after decay: the step moved us 0.4 / 0.4 = 1 m
  wm.applyBodySense(b);
  EXPECT_NEAR(wm.ball().pos.x(), -4.0, 1e-9);
  EXPECT_NEAR(wm.ball().vel.x(), 0.94, 1e-9);
  EXPECT_NEAR(wm.self().pos.x(), -9.0, 1e-9);
  EXPECT_NEAR(wm.self().vel.x(), 0.4, 1e-9);
  // A turn we sent is applied with the inertia at our speed (0.4 m/cycle: 60 / (1 + 5 * 0.4) = 20).
  CommandSet sent;
  sent.body = BodyCommand::turn(60.0);
  wm.recordCommand(sent);
  b.time = 3;
  b.turn_count = 1;
  b.speed = 0.16;
  wm.applyBodySense(b);
  EXPECT_NEAR(wm.self().body.degrees(), 20.0, 1e-9);
}

TEST(WorldModel, OwnKickMovesTheBallBeforeTheNextSee) {
  WorldModel wm("Alpha");
  wm.applyInit({false, Side::Left, 1, PlayMode::PlayOn});
  BodySense b;
  b.time = 1;
  wm.applyBodySense(b);
  VisualObservation see;
  see.time = 1;
  see.landmarks.push_back({0, 10.0, 0.0, 0.0, 0.0});
  see.lines.push_back({1, 62.5, 90.0});
  see.ball = SeenBall{0.5, 0.0, 0.0, 0.0, false};
  wm.applySee(see);
  ASSERT_TRUE(wm.ballKickable());
  CommandSet sent;
  sent.body = BodyCommand::kick(100, 0);
  wm.recordCommand(sent);
  b.time = 2;
  b.kick_count = 1;
  wm.applyBodySense(b);
  // dist_ball = 0.5 - 0.385 = 0.115: rate 0.027 * (1 - 0.25 * 0.115 / 0.7) = 0.0258911...
  const double accel = 100 * 0.027 * (1 - 0.25 * 0.115 / 0.7);
  EXPECT_NEAR(wm.ball().vel.x(), accel * 0.94, 1e-6);
  EXPECT_NEAR(wm.ball().pos.x(), -10.0 + 0.5 + accel, 1e-6);
}

TEST(WorldModel, TracksAnonymousPlayersByNearestNeighbour) {
  WorldModel wm("Alpha");
  wm.applyInit({false, Side::Left, 1, PlayMode::PlayOn});
  BodySense b;
  VisualObservation see;
  see.landmarks.push_back({0, 10.0, 0.0, 0.0, 0.0});
  see.lines.push_back({1, 62.5, 90.0});
  SeenPlayer far;
  far.team = "Beta";
  far.dist = 30.0;
  far.dir = 0.0;
  see.players.push_back(far);
  for (int t = 1; t <= 4; ++t) {
    b.time = t;
    wm.applyBodySense(b);
    see.time = t;
    see.players[0].dist = 30.0 + 0.8 * t;  // moving away, without a number
    wm.applySee(see);
  }
  ASSERT_EQ(wm.opponents().size(), 1u);
  const int id = wm.opponents()[0]->track_id;
  // Now close enough to show its number: still the same track.
  b.time = 5;
  wm.applyBodySense(b);
  see.time = 5;
  see.players[0].dist = 34.0;
  see.players[0].unum = 9;
  wm.applySee(see);
  ASSERT_EQ(wm.opponents().size(), 1u);
  EXPECT_EQ(wm.opponents()[0]->track_id, id);
  EXPECT_EQ(wm.opponents()[0]->unum, 9);
  // Blended with the prediction (the track had no velocity), within the see's distance error at 34 m.
  EXPECT_NEAR(wm.opponents()[0]->pos.x(), 24.0, 0.03 * 34.0 + 0.05);
  EXPECT_LE(wm.opponents()[0]->pos.x(), 24.0);
}

TEST(WorldModel, BallRaceAndConfidence) {
  WorldModel wm("Alpha");
  wm.applyInit({false, Side::Left, 1, PlayMode::PlayOn});
  BodySense b;
  b.time = 1;
  wm.applyBodySense(b);
  VisualObservation see;
  see.time = 1;
  see.landmarks.push_back({0, 10.0, 0.0, 0.0, 0.0});
  see.lines.push_back({1, 62.5, 90.0});
  see.ball = SeenBall{10.0, 0.0, 0.0, 0.0, false};  // ball at (0, 0)
  SeenPlayer mate;
  mate.team = "Alpha";
  mate.unum = 7;
  mate.dist = 8.0;
  mate.dir = 10.0;
  SeenPlayer opp;
  opp.team = "Beta";
  opp.unum = 3;
  opp.dist = 25.0;  // (15, -2.2): 15 m from the ball, we are 10 m away
  opp.dir = -5.0;
  see.players = {mate, opp};
  wm.applySee(see);
  const BallRace race = wm.ballRace();
  EXPECT_GE(race.self_cycles, 0);
  ASSERT_NE(race.fastest_teammate, nullptr);
  EXPECT_EQ(race.fastest_teammate->unum, 7);
  ASSERT_NE(race.fastest_opponent, nullptr);
  EXPECT_LT(race.self_cycles, race.opponent_cycles);
  EXPECT_TRUE(race.ourBall());
  EXPECT_EQ(wm.nearestToBall(TeamRelation::Ours)->unum, 7);
  // Confidence decays linearly over 100 cycles.
  EXPECT_DOUBLE_EQ(wm.ball().confidence(51), 0.5);
  EXPECT_DOUBLE_EQ(wm.ball().confidence(500), 0.0);
}

}  // namespace
}  // namespace pg

namespace pg {
namespace {

// Two consecutive sights of a resting ball are blended; a sight far from the prediction replaces it.
TEST(WorldModel, BallFilterBlendsConsistentSightsAndResetsOnKicks) {
  WorldModel wm("Alpha");
  wm.applyInit({false, Side::Left, 1, PlayMode::PlayOn});
  VisualObservation see;
  see.landmarks.push_back({0, 10.0, 0.0, 0.0, 0.0});
  see.lines.push_back({1, 62.5, 90.0});
  BodySense b;
  const auto sight = [&](int t, double dist) {
    b.time = t;
    wm.applyBodySense(b);
    see.time = t;
    see.ball = SeenBall{dist, 0.0, 0.0, 0.0, false};
    wm.applySee(see);
  };
  sight(1, 10.0);
  EXPECT_NEAR(wm.ball().pos.x(), 0.0, 1e-9);
  sight(2, 10.4);  // within the quantisation error at 10 m
  EXPECT_GT(wm.ball().pos.x(), 0.0);
  EXPECT_LT(wm.ball().pos.x(), 0.4);
  const double after_two = wm.ball().pos_error;
  EXPECT_LT(after_two, 0.03 * 10.4 + 0.03);
  sight(3, 20.0);  // 10 m away from the prediction: someone kicked it
  EXPECT_NEAR(wm.ball().pos.x(), 10.0, 1e-9);
}

}  // namespace
}  // namespace pg

namespace pg {
namespace {

// A team-less close sighting (P) behind us must not pull a numbered opponent seen 10 m away onto itself.
TEST(WorldModel, CloseAnonymousSightingDoesNotStealANumberedTrack) {
  WorldModel wm("Alpha");
  wm.applyInit({false, Side::Left, 1, PlayMode::PlayOn});
  VisualObservation see;
  see.landmarks.push_back({0, 10.0, 0.0, 0.0, 0.0});
  see.lines.push_back({1, 62.5, 90.0});
  BodySense b;
  SeenPlayer opp;
  opp.team = "Beta";
  opp.unum = 3;
  opp.dist = 4.0;
  opp.dir = 0.0;
  b.time = 1;
  wm.applyBodySense(b);
  see.time = 1;
  see.players = {opp};
  wm.applySee(see);
  SeenPlayer close;
  close.close_form = true;
  close.dist = 1.0;
  close.dir = 180.0;
  // Three cycles without a see: the opponent could have moved ~3 m, but a team-less sighting 5 m away
  // is still not taken for it.
  for (int t = 2; t <= 4; ++t) {
    b.time = t;
    wm.applyBodySense(b);
  }
  b.time = 5;
  wm.applyBodySense(b);
  see.time = 5;
  see.players = {close};
  wm.applySee(see);
  const Player* three = wm.opponent(3);
  ASSERT_NE(three, nullptr);
  EXPECT_NEAR(three->pos.x(), -6.0, 1e-6);
  ASSERT_EQ(wm.players().size(), 2u);
  const Player& other = wm.players()[1];
  EXPECT_EQ(other.team, TeamRelation::Unknown);
  EXPECT_NEAR(other.pos.x(), -11.0, 1e-6);
}

}  // namespace
}  // namespace pg

namespace pg {
namespace {

// The back-pass knowledge: our own kick (kick counter), a k-flagged player at the ball, the nearest
// player when the ball changes course; a restart clears it, play_on after a set play keeps it.
TEST(WorldModel, RemembersWhoTouchedTheBallLast) {
  WorldModel wm("Alpha");
  wm.applyInit({false, Side::Left, 1, PlayMode::PlayOn});
  VisualObservation see;
  see.landmarks.push_back({0, 10.0, 0.0, 0.0, 0.0});  // self at (-10, 0), facing +x
  see.lines.push_back({1, 62.5, 90.0});
  BodySense b;
  b.time = 1;
  wm.applyBodySense(b);
  see.time = 1;
  see.ball = SeenBall{0.5, 0.0, 0.0, 0.0, false};
  wm.applySee(see);
  EXPECT_EQ(wm.lastBallTouch().team, TeamRelation::Unknown);
  EXPECT_FALSE(wm.ballLastTouchedByUs());

  // We kick: known from the counter.
  CommandSet sent;
  sent.body = BodyCommand::kick(100, 0);
  wm.recordCommand(sent);
  b.time = 2;
  b.kick_count = 1;
  wm.applyBodySense(b);
  EXPECT_TRUE(wm.ballLastTouchedByUs());
  EXPECT_TRUE(wm.lastBallTouch().by_self);

  // An opponent 0.8 m from the ball, flagged k: theirs.
  b.time = 3;
  wm.applyBodySense(b);
  see.time = 3;
  see.ball = SeenBall{10.0, 0.0, 0.0, 0.0, false};  // ball at rest at (0, 0)
  SeenPlayer opp;
  opp.team = "Beta";
  opp.unum = 9;
  opp.dist = 10.8;
  opp.dir = 0.0;
  opp.kicked = true;
  see.players = {opp};
  wm.applySee(see);
  EXPECT_EQ(wm.lastBallTouch().team, TeamRelation::Theirs);
  EXPECT_EQ(wm.lastBallTouch().unum, 9);
  EXPECT_FALSE(wm.ballLastTouchedByUs());

  // A teammate 0.5 m from the ball when it jumps 9 m off the prediction: ours.
  b.time = 4;
  wm.applyBodySense(b);
  see.time = 4;
  see.ball = SeenBall{16.0, 30.0, 0.0, 0.0, false};  // ball at (3.86, 8)
  SeenPlayer mate;
  mate.team = "Alpha";
  mate.unum = 4;
  mate.dist = 16.5;
  mate.dir = 30.0;
  see.players = {mate};
  wm.applySee(see);
  EXPECT_EQ(wm.lastBallTouch().team, TeamRelation::Ours);
  EXPECT_FALSE(wm.lastBallTouch().by_self);
  EXPECT_TRUE(wm.ballLastTouchedByUs());

  // A player 3 m from a ball that moves as predicted has not touched it ...
  b.time = 5;
  wm.applyBodySense(b);
  see.time = 5;
  see.ball = SeenBall{16.0, 30.0, 0.0, 0.0, false};
  opp.dir = 30.0;
  opp.dist = 19.0;
  opp.kicked = false;
  see.players = {opp};
  wm.applySee(see);
  EXPECT_TRUE(wm.ballLastTouchedByUs());
  // ... one at the ball, with no teammate nearer, may have: theirs.
  b.time = 6;
  wm.applyBodySense(b);
  see.time = 6;
  see.players[0].dist = 16.6;
  wm.applySee(see);
  EXPECT_EQ(wm.lastBallTouch().team, TeamRelation::Theirs);

  // A teammate's kick say (said the cycle after its kick took place, heard one cycle later) is
  // believed over sights near the ball, unless a sight is newer than the kick it tells of.
  HearMessage said;
  said.time = 7;
  said.sender = HearSender::Teammate;
  said.unum = 5;
  said.text = std::string(kKickSay);
  wm.applyHear(said);
  EXPECT_TRUE(wm.ballLastTouchedByUs());
  EXPECT_TRUE(wm.lastBallTouch().heard);
  EXPECT_EQ(wm.lastBallTouch().unum, 5);
  EXPECT_EQ(wm.lastBallTouch().cycle, 5);
  b.time = 7;
  wm.applyBodySense(b);
  see.time = 7;
  wm.applySee(see);  // the unflagged opponent still next to the ball
  EXPECT_TRUE(wm.ballLastTouchedByUs());
  // A k-flagged opponent next to a ball that keeps its course missed it (the flag shows failed kicks).
  b.time = 8;
  wm.applyBodySense(b);
  see.time = 8;
  see.players[0].kicked = true;
  wm.applySee(see);
  EXPECT_TRUE(wm.ballLastTouchedByUs());
  // An opponent's say: theirs.
  said.time = 9;
  said.sender = HearSender::Opponent;
  wm.applyHear(said);
  EXPECT_EQ(wm.lastBallTouch().team, TeamRelation::Theirs);

  // A restart forgets it; play_on after it does not.
  HearMessage hear;
  hear.time = 10;
  hear.sender = HearSender::Referee;
  hear.referee.play_mode = PlayMode::KickInLeft;
  wm.applyHear(hear);
  EXPECT_EQ(wm.lastBallTouch().team, TeamRelation::Unknown);
  // A say about a kick before the restart, heard after it, does not count.
  said.time = 10;
  said.sender = HearSender::Teammate;
  wm.applyHear(said);
  EXPECT_EQ(wm.lastBallTouch().team, TeamRelation::Unknown);
}

// The kick say tells of kicks that took place: a kick command the server refused (its counter did
// not rise: the ball out of reach, or a mode without kicks) is not one, and nobody is told of it.
TEST(WorldModel, OnlyAKickThatTookPlaceIsAnnounced) {
  WorldModel wm("Alpha");
  wm.applyInit({false, Side::Left, 7, PlayMode::PlayOn});
  BodySense b;
  b.time = 1;
  wm.applyBodySense(b);
  EXPECT_FALSE(wm.kickedLastStep());
  // A kick sent, the counter unchanged at the next sense_body: refused.
  CommandSet sent;
  sent.body = BodyCommand::kick(100, 0);
  wm.recordCommand(sent);
  b.time = 2;
  wm.applyBodySense(b);
  EXPECT_FALSE(wm.kickedLastStep());
  EXPECT_FALSE(wm.ballLastTouchedByUs());
  // Sent again, and this time the counter rose: announced in this cycle, about cycle 2.
  wm.recordCommand(sent);
  b.time = 3;
  b.kick_count = 1;
  wm.applyBodySense(b);
  EXPECT_TRUE(wm.kickedLastStep());
  EXPECT_EQ(wm.lastBallTouch().cycle, 2);
  // No kick in the cycle after: nothing more to announce.
  wm.recordCommand(CommandSet{});
  b.time = 4;
  wm.applyBodySense(b);
  EXPECT_FALSE(wm.kickedLastStep());
  // A counter that rose without a kick of ours sent (another command counted) is not ours either.
  CommandSet dash;
  dash.body = BodyCommand::dash(50, 0);
  wm.recordCommand(dash);
  b.time = 5;
  b.kick_count = 2;
  wm.applyBodySense(b);
  EXPECT_FALSE(wm.kickedLastStep());

  // The goalkeeper hearing that say at time T takes the kick as made at T - 2, by a teammate.
  WorldModel keeper("Alpha");
  keeper.applyInit({false, Side::Left, 1, PlayMode::PlayOn});
  keeper.setGoalie(true);
  BodySense kb;
  kb.time = 10;
  keeper.applyBodySense(kb);
  HearMessage said;
  said.time = 10;
  said.sender = HearSender::Teammate;
  said.unum = 7;
  said.text = std::string(kKickSay);
  keeper.applyHear(said);
  EXPECT_TRUE(keeper.ballLastTouchedByUs());
  EXPECT_EQ(keeper.lastBallTouch().cycle, 10 - kKickSayDelay);
}

}  // namespace
}  // namespace pg
