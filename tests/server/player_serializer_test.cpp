// The protocol families of player clients (player_serializer.h): which sense_body fields, see flags,
// hear forms and parameter forms each version gets, as rcssserver 19's serializers print them.
#include <gtest/gtest.h>

#include <regex>
#include <sstream>

#include "common/params/param_io.h"
#include "server/sensors/aural_sensor.h"
#include "server/sensors/body_sensor.h"
#include "server/sensors/player_serializer.h"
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
  PlayerState& add(PlayerId id, Vec2 pos, double version, double body = 0.0) {
    PlayerState& p = world.player(id);
    p.connected = p.enabled = true;
    p.synch_see = version >= 18.0;
    p.version = version;
    p.pos = pos;
    p.body_committed = body;
    p.stamina = 8000;
    p.effort = 1;
    p.capacity = 130600;
    p.recovery = 1;
    return p;
  }
  std::string senseBody(PlayerId who) {
    MessageBuffer out;
    buildSenseBody(world, sp, who, out);
    return out.str();
  }
  std::string see(PlayerId who, std::uint64_t seed = 3) {
    VisualSensor sensor(sp, types);
    std::mt19937_64 rng(seed);
    MessageBuffer out;
    sensor.build(world, who, rng, out);
    return out.str();
  }
};

const PlayerId kMe{Side::Left, 1};

// The top-level field names of a sense_body, in order.
std::vector<std::string> bodyFields(const std::string& msg) {
  std::vector<std::string> out;
  int depth = 0;
  for (std::size_t i = 0; i < msg.size(); ++i) {
    if (msg[i] == '(') {
      ++depth;
      if (depth == 2) {
        const auto end = msg.find_first_of(" )", i + 1);
        out.push_back(msg.substr(i + 1, end - i - 1));
      }
    } else if (msg[i] == ')') {
      --depth;
    }
  }
  return out;
}

const std::vector<std::string> kV7Fields = {"view_mode", "stamina", "speed", "head_angle", "kick", "dash", "turn",
                                            "say", "turn_neck", "catch", "move", "change_view"};

std::vector<std::string> plus(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

TEST(PlayerSerializer, SenseBodyFieldsPerVersionFamily) {
  const auto v8 = plus(kV7Fields, {"arm", "focus", "tackle"});
  const auto v12 = plus(v8, {"collision"});
  const auto v14 = plus(v12, {"foul"});
  auto v18 = kV7Fields;
  v18.push_back("change_focus");
  v18 = plus(v18, {"arm", "focus", "tackle", "collision", "foul", "focus_point"});
  const std::vector<std::pair<double, std::vector<std::string>>> cases = {
      {7, kV7Fields}, {8, v8},   {9.3, v8}, {11, v8},  {12, v12}, {13, v12},
      {14, v14},      {17, v14}, {18, v18}, {19, v18}};
  for (const auto& [version, fields] : cases) {
    Scene s;
    s.add(kMe, {0, 0}, version);
    EXPECT_EQ(bodyFields(s.senseBody(kMe)), fields) << "version " << version << ": " << s.senseBody(kMe);
  }
}

TEST(PlayerSerializer, StaminaCapacityFromVersion13) {
  for (double version : {7.0, 9.3, 12.0}) {
    Scene s;
    s.add(kMe, {0, 0}, version);
    EXPECT_NE(s.senseBody(kMe).find(" (stamina 8000 1) (speed "), std::string::npos) << version;
  }
  for (double version : {13.0, 19.0}) {
    Scene s;
    s.add(kMe, {0, 0}, version);
    EXPECT_NE(s.senseBody(kMe).find(" (stamina 8000 1 130600) (speed "), std::string::npos) << version;
  }
}

TEST(PlayerSerializer, Version9SenseBodyIsWhatTheUvAParserReads) {
  Scene s;
  PlayerState& p = s.add(kMe, {0, 0}, 9.3);
  p.counters.kick = 3;
  p.counters.dash = 5;
  EXPECT_EQ(s.senseBody(kMe),
            "(sense_body 0 (view_mode high normal) (stamina 8000 1) (speed 0 0) (head_angle 0) (kick 3) (dash 5)"
            " (turn 0) (say 0) (turn_neck 0) (catch 0) (move 0) (change_view 0) (arm (movable 0) (expires 0)"
            " (target 0 0) (count 0)) (focus (target none) (count 0)) (tackle (expires 0) (count 0)))");
}

TEST(PlayerSerializer, SeenPlayerFlagsAndPointingPerVersion) {
  // A tackling teammate, a kicking opponent that points its arm.
  auto scene = [](double version) {
    auto s = std::make_unique<Scene>();
    s->add(kMe, {0, 0}, version);
    s->add({Side::Left, 2}, {5, 0}, 19).tackle_cycles = 3;
    PlayerState& kicker = s->add({Side::Right, 7}, {5, 2}, 19, 180);
    kicker.slots.kick_cycles = 0;
    kicker.arm.timer = 0;
    kicker.arm.target = {0, 2};
    return s;
  };
  const std::regex tackler(R"(\(\(p "Alpha" 2\) 5 0 [-0-9. ]+?( t)?\))");
  const std::regex kicker(R"(\(\(p "Beta" 7\) 5.5 22 [-0-9.]+ [-0-9.]+ [-0-9]+ [-0-9]+( [-0-9]+)?( k)?\))");
  for (double version : {7.0, 9.3, 13.0, 19.0}) {
    const std::string see = scene(version)->see(kMe);
    std::smatch t, k;
    ASSERT_TRUE(std::regex_search(see, t, tackler)) << version << ": " << see;
    ASSERT_TRUE(std::regex_search(see, k, kicker)) << version << ": " << see;
    EXPECT_EQ(t[1].matched, version >= 8) << version << ": " << t[0];
    EXPECT_EQ(k[1].matched, version >= 8) << version << ": pointing " << k[0];
    EXPECT_EQ(k[2].matched, version >= 13) << version << ": kick flag " << k[0];
  }
}

TEST(PlayerSerializer, OldClientsFadeByTheFixedLengthsAroundThemselves) {
  const PlayerType type = PlayerType::fromServerParam(ServerParam{});
  const VisualFade old = PlayerSerializer::forVersion(9).fade(type);
  EXPECT_EQ(old.unum_far, 20.0);
  EXPECT_EQ(old.unum_too_far, 40.0);
  EXPECT_EQ(old.team_far, 40.0);
  EXPECT_EQ(old.team_too_far, 60.0);
  EXPECT_EQ(old.flag_far, 20.0);
  EXPECT_EQ(old.ball_too_far, 40.0);
  const VisualFade v18 = PlayerSerializer::forVersion(18).fade(type);
  EXPECT_EQ(v18.team_far, type.team_far_length);
  EXPECT_EQ(v18.flag_far, type.flag_chg_far_length);
  EXPECT_FALSE(PlayerSerializer::forVersion(17).focusPointNoise());
  EXPECT_TRUE(PlayerSerializer::forVersion(18).focusPointNoise());
  // A player 50 m away: a v9 observer loses its team half of the time; a v19 one never (the type's
  // team lengths are the pitch diagonal).
  int anonymous9 = 0, anonymous19 = 0;
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    for (double version : {9.0, 19.0}) {
      Scene s;
      s.add(kMe, {-25, 0}, version);
      s.add({Side::Right, 5}, {25, 0}, 19);
      const std::string see = s.see(kMe, seed);
      if (see.find("((p) ") != std::string::npos) ++(version < 18 ? anonymous9 : anonymous19);
    }
  }
  EXPECT_EQ(anonymous19, 0);
  EXPECT_GT(anonymous9, 60);
  EXPECT_LT(anonymous9, 140);
}

TEST(PlayerSerializer, HearFormsPerVersion) {
  MessageBuffer out;
  PlayerSerializer::forVersion(7).playerHear(12, -30, true, 4, "hi", out);
  EXPECT_EQ(out.str(), "(hear 12 -30 \"hi\")");
  for (double version : {8.0, 9.3, 19.0}) {
    out.clear();
    PlayerSerializer::forVersion(version).playerHear(12, -30, true, 4, "hi", out);
    EXPECT_EQ(out.str(), "(hear 12 -30 our 4 \"hi\")");
    out.clear();
    PlayerSerializer::forVersion(version).playerHear(12, 45, false, 4, "hi", out);
    EXPECT_EQ(out.str(), "(hear 12 45 opp \"hi\")");
  }
  out.clear();
  PlayerSerializer::forVersion(7).selfHear(3, "x", out);
  EXPECT_EQ(out.str(), "(hear 3 self \"x\")");
}

TEST(PlayerSerializer, HearGoesOutInEachListenersDialect) {
  Scene s;
  s.sp.hear_max = s.sp.hear_inc = s.sp.hear_decay = 1;
  s.add(kMe, {0, 0}, 19);
  s.add({Side::Left, 2}, {5, 0}, 7).ear.complete = {true, true};
  s.add({Side::Left, 3}, {0, 5}, 9).ear.complete = {true, true};
  AuralSensor aural(s.sp);
  SayMessage say;
  say.speaker = kMe;
  say.position = {0, 0};
  say.text = "go";
  say.time = 0;
  std::map<int, std::string> heard;
  const auto send = [&](PlayerId id, std::string_view text) { heard[id.unum] += std::string(text); };
  aural.deliverAtOnce(s.world, {say}, send);  // version 7 hears at once
  EXPECT_EQ(heard[2], "(hear 0 180 \"go\")");
  EXPECT_TRUE(heard[1].empty());
  EXPECT_TRUE(heard[3].empty());
  aural.queue({say});
  std::mt19937_64 rng(1);
  aural.deliver(s.world, rng, send);
  EXPECT_EQ(heard[1], "(hear 0 self \"go\")");
  EXPECT_EQ(heard[2], "(hear 0 180 \"go\")");
  EXPECT_EQ(heard[3], "(hear 0 -90 our 1 \"go\")");
}

std::vector<std::string> words(const std::string& msg) {
  std::istringstream in(msg);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

TEST(PlayerSerializer, Version7ParametersArePositional) {
  const ServerParam sp;
  const PlayerParam pp;
  const PlayerSerializer& v7 = PlayerSerializer::forVersion(7);
  const auto server = words(v7.serverParam(sp, 7));
  ASSERT_EQ(server.size(), 1u + 103u);  // "(server_param" and rcssserver's 103 values
  EXPECT_EQ(server[0], "(server_param");
  EXPECT_EQ(server[1], "14.02");       // goal_width
  EXPECT_EQ(server[37], "1.7");        // control_radius_width = control_radius - player_size
  EXPECT_EQ(server[52], "1.085");      // kickable_area = player_size + kickable_margin + ball_size
  EXPECT_EQ(server[70], "3000");       // half_time in cycles
  EXPECT_EQ(server[75], "300");        // lcm_step
  EXPECT_EQ(server[88], "-1");         // the quantise steps of an option rcssserver is built without
  EXPECT_EQ(server[103], "100)");      // drop_ball_time
  const auto player = words(v7.playerParam(pp, 7));
  ASSERT_EQ(player.size(), 1u + 19u);
  EXPECT_EQ(player[1], "18");  // player_types
  const auto type = words(v7.playerType(PlayerType::fromServerParam(sp), 7));
  ASSERT_EQ(type.size(), 2u + 11u);  // the head, the id, the values
  EXPECT_EQ(type[0], "(player_type");
  EXPECT_EQ(type[1], "0");
}

TEST(PlayerSerializer, NamedParametersFromVersion8KeepTheirFirstVersion) {
  const ServerParam sp;
  const PlayerSerializer& v9 = PlayerSerializer::forVersion(9);
  const std::string server9 = v9.serverParam(sp, 9);
  EXPECT_EQ(server9.rfind("(server_param (", 0), 0u);
  EXPECT_NE(server9.find("(goal_width 14.02)"), std::string::npos);
  EXPECT_EQ(server9.find("(synch_see_offset "), std::string::npos);  // came with 12
  EXPECT_NE(PlayerSerializer::forVersion(12).serverParam(sp, 12).find("(synch_see_offset "), std::string::npos);
  EXPECT_EQ(v9.playerType(PlayerType::fromServerParam(sp), 9).find("kick_power_rate"), std::string::npos);
  EXPECT_NE(PlayerSerializer::forVersion(14).playerType(PlayerType::fromServerParam(sp), 14).find("kick_power_rate"),
            std::string::npos);
  EXPECT_EQ(PlayerSerializer::forVersion(19).serverParam(sp, 19), serializeServerParam(sp, 19));
}

TEST(PlayerSerializer, FullstateLayoutPerFamily) {
  Scene s;
  s.add(kMe, {0, 0}, 9).goalie = true;
  s.add({Side::Left, 2}, {5, 0}, 9).type = 3;
  MessageBuffer out;
  buildFullstate(s.world, s.sp, kMe, out);
  EXPECT_NE(out.str().find(" ((p l 1 g) 0 0 0 0 0 0 (stamina 8000 1 1))"), std::string::npos) << out.str();
  EXPECT_NE(out.str().find(" ((p l 2 3) 5 0"), std::string::npos) << out.str();
  EXPECT_NE(out.str().find(" (count 0 0 0 0 0 0 0 0) "), std::string::npos) << out.str();
  s.world.player(kMe).version = 19;
  out.clear();
  buildFullstate(s.world, s.sp, kMe, out);
  EXPECT_NE(out.str().find(" ((p l 1 g 0) 0 0 0 0 0 0 (focus_point 0 0) (stamina 8000 1 1 130600))"),
            std::string::npos)
      << out.str();
}

// rcssserver's v5 full state, which v7 clients get: no counts or arm, (ball ...), (l_UNUM ...) with
// values quantised to 0.001, the stamina to an integer, effort and recovery to 0.0001; and the score
// slip (with a left team the first figure is the right team's goals, the second 0).
TEST(PlayerSerializer, Version7FullstateIsRcssserversVersion5Layout) {
  Scene s;
  PlayerState& me = s.add(kMe, {-9.4, 0.00049}, 7, 45.00001);
  me.goalie = true;
  me.vel = Vec2(0.24, -0.0004);
  me.stamina = 7999.9;
  me.effort = 0.99996;
  me.recovery = 0.87654;
  s.add({Side::Right, 4}, {5, 1.23456}, 9).type = 3;
  s.world.ball.pos = Vec2(1.23456, -2);
  s.world.game.score = {2, 3};
  MessageBuffer out;
  buildFullstate(s.world, s.sp, kMe, out);
  EXPECT_EQ(out.str(),
            "(fullstate 0 (pmode before_kick_off) (vmode high normal) (score 3 0) (ball 1.235 -2 0 0)"
            " (l_1 -9.4 0 0.24 -0 45 0 7999 1 0.8765) (r_4 5 1.235 0 0 0 0 8000 1 1))");
}

TEST(PlayerSerializer, FamiliesAndTheirVersions) {
  const std::vector<std::pair<double, int>> cases = {{7, 7},   {8, 8},   {9.3, 8}, {11.9, 8}, {12, 12},
                                                     {13, 13}, {14, 14}, {17, 14}, {18, 18},  {19.5, 18}};
  for (const auto& [version, family] : cases) EXPECT_EQ(PlayerSerializer::forVersion(version).family(), family);
  EXPECT_FALSE(supportedPlayerVersion(6.9));
  EXPECT_TRUE(supportedPlayerVersion(7));
  EXPECT_TRUE(supportedPlayerVersion(19.9));
  EXPECT_FALSE(supportedPlayerVersion(20));
  EXPECT_FALSE(PlayerSerializer::forVersion(7).warnsUnterminated());
  EXPECT_TRUE(PlayerSerializer::forVersion(8).warnsUnterminated());
  EXPECT_FALSE(PlayerSerializer::forVersion(17).synchSeeAtInit());
  EXPECT_TRUE(PlayerSerializer::forVersion(18).synchSeeAtInit());
  EXPECT_EQ(visualSendInterval(ViewWidth::Normal, true), 4);
  EXPECT_EQ(visualSendInterval(ViewWidth::Narrow, true), 2);
  EXPECT_EQ(visualSendInterval(ViewWidth::Wide, true), 8);
  EXPECT_EQ(visualSendInterval(ViewWidth::Normal, false), 2);
}

}  // namespace
}  // namespace pg::server
