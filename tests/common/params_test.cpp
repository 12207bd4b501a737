#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <map>

#include "capture_log.h"
#include "common/params/param_io.h"

namespace pg {
namespace {

// name -> value text of a captured (server_param ...) style message.
std::map<std::string, std::string> entries(const std::string& message) {
  sexp::Document doc;
  EXPECT_FALSE(doc.parse(message));
  std::map<std::string, std::string> out;
  for (sexp::Node e = doc.top().first().next(); e.valid(); e = e.next()) {
    const sexp::Node v = e.child(1);
    out[std::string(e.head())] = v.isString() ? "\"" + std::string(v.text()) + "\"" : std::string(v.text());
  }
  return out;
}

class RealServerMessages : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto all = test::receivedDatagrams("rcssserver-19/session-v19.log");
    server_param = test::firstDatagramStartingWith(all, "(server_param ");
    player_param = test::firstDatagramStartingWith(all, "(player_param ");
    type0 = test::firstDatagramStartingWith(all, "(player_type (id 0)");
    type1 = test::firstDatagramStartingWith(all, "(player_type (id 1)");
    ASSERT_FALSE(server_param.empty());
    ASSERT_FALSE(player_param.empty());
    ASSERT_FALSE(type0.empty());
  }
  std::string server_param, player_param, type0, type1;
};

TEST_F(RealServerMessages, OurDefaultsEqualTheRealServersExceptTheCaptureOverrides) {
  // The capture ran with these parameters changed on the command line (its header says so).
  const std::set<std::string> overridden{"auto_mode", "connect_wait", "nr_extra_halfs", "penalty_shoot_outs",
                                         "game_logging", "text_logging", "synch_mode"};
  const auto real = entries(server_param);
  const auto ours = entries(serializeServerParam(ServerParam{}, 19));
  ASSERT_EQ(real.size(), 200u);
  ASSERT_EQ(ours.size(), 200u);
  for (const auto& [name, value] : real) {
    ASSERT_TRUE(ours.count(name)) << name;
    if (!overridden.count(name)) {
      EXPECT_EQ(ours.at(name), value) << name;
    }
  }
}

TEST_F(RealServerMessages, SerialisationMatchesByteForByteAfterReadingTheRealValues) {
  ServerParam sp;
  ParamDiagnostics diags;
  sexp::Document doc;
  ASSERT_FALSE(doc.parse(server_param));
  ASSERT_FALSE(readServerParam(sp, doc.top(), diags));
  EXPECT_TRUE(diags.messages().empty());
  EXPECT_TRUE(sp.synch_mode);
  EXPECT_EQ(sp.connect_wait, 30);
  EXPECT_EQ(serializeServerParam(sp, 19), server_param);

  PlayerParam pp;
  ASSERT_FALSE(doc.parse(player_param));
  ASSERT_FALSE(readPlayerParam(pp, doc.top(), diags));
  EXPECT_EQ(pp.random_seed, 42);
  EXPECT_EQ(serializePlayerParam(pp, 19), player_param);
}

TEST_F(RealServerMessages, PlayerTypeZeroIsTheServerParamDefaults) {
  EXPECT_EQ(serializePlayerType(PlayerType::fromServerParam(ServerParam{}), 19), type0);
  PlayerType t1;
  ParamDiagnostics diags;
  sexp::Document doc;
  ASSERT_FALSE(doc.parse(type1));
  ASSERT_FALSE(readPlayerType(t1, doc.top(), diags));
  EXPECT_EQ(t1.id, 1);
  EXPECT_DOUBLE_EQ(t1.stamina_inc_max, 49.9988);
  EXPECT_DOUBLE_EQ(t1.player_decay, 0.459309);
  EXPECT_EQ(serializePlayerType(t1, 19), type1);
}

TEST(ServerParamDefaults, SpecValuesAndDerivedFigures) {
  const ServerParam sp;
  EXPECT_DOUBLE_EQ(sp.ball_decay, 0.94);
  EXPECT_DOUBLE_EQ(sp.player_decay, 0.4);
  EXPECT_DOUBLE_EQ(sp.kickable_margin, 0.7);
  EXPECT_DOUBLE_EQ(sp.stamina_max, 8000.0);
  EXPECT_DOUBLE_EQ(sp.stamina_capacity, 130600.0);
  EXPECT_DOUBLE_EQ(sp.visible_distance, 3.0);
  EXPECT_EQ(sp.drop_ball_time, 100);
  EXPECT_EQ(sp.half_time, 300);
  EXPECT_EQ(sp.nr_extra_halfs, 2);
  EXPECT_TRUE(sp.penalty_shoot_outs);
  EXPECT_FALSE(sp.synch_mode);
  EXPECT_EQ(sp.landmark_file, "~/.rcssserver-landmark.xml");
  EXPECT_NEAR(sp.kickableArea(), 1.085, 1e-12);
  EXPECT_EQ(sp.halfTimeCycles(), 3000);
  EXPECT_EQ(sp.normalTimeCycles(), 6000);
  EXPECT_EQ(sp.extraHalfTimeCycles(), 1000);
  const PlayerType t0 = PlayerType::fromServerParam(sp);
  EXPECT_NEAR(t0.team_far_length, 125.096, 1e-3);
  EXPECT_NEAR(t0.catchableAreaLengthMax(sp), 1.2, 1e-12);
  EXPECT_NEAR(t0.realSpeedMax(sp), 1.0, 1e-12);  // 100 * 0.006 / 0.6
}

TEST(ServerParamVersions, OlderClientsGetFewerEntries) {
  const auto v18 = entries(serializeServerParam(ServerParam{}, 18));
  EXPECT_EQ(v18.size(), 196u);
  EXPECT_FALSE(v18.count("dist_noise_rate"));
  EXPECT_TRUE(v18.count("max_catch_angle"));
  EXPECT_EQ(serializePlayerType(PlayerType{}, 18).find("dist_noise_rate"), std::string::npos);
}

TEST(ParamIo, UnknownNamesAreKeptAndWarnedAboutOnce) {
  ServerParam sp;
  ParamDiagnostics diags;
  sexp::Document doc;
  ASSERT_FALSE(doc.parse("(server_param (ball_decay 0.9)(future_thing 3)(future_thing 4))"));
  ASSERT_FALSE(readServerParam(sp, doc.top(), diags));
  EXPECT_DOUBLE_EQ(sp.ball_decay, 0.9);
  EXPECT_EQ(sp.unknown.at("future_thing"), "4");
  ASSERT_EQ(diags.messages().size(), 1u);
  EXPECT_NE(diags.messages()[0].find("future_thing"), std::string::npos);
}

TEST(ParamIo, MalformedValuesAreErrorsNamingTheParameter) {
  ServerParam sp;
  ParamDiagnostics diags;
  sexp::Document doc;
  ASSERT_FALSE(doc.parse("(server_param (half_time 3.5))"));
  auto err = readServerParam(sp, doc.top(), diags);
  ASSERT_TRUE(err);
  EXPECT_NE(err->find("half_time"), std::string::npos);
  EXPECT_EQ(sp.half_time, 300);

  ASSERT_FALSE(doc.parse("(server_param (synch_mode maybe))"));
  err = readServerParam(sp, doc.top(), diags);
  ASSERT_TRUE(err);
  EXPECT_NE(err->find("synch_mode"), std::string::npos);

  ASSERT_FALSE(doc.parse("(server_param (ball_decay))"));
  EXPECT_TRUE(readServerParam(sp, doc.top(), diags));
  ASSERT_FALSE(doc.parse("(player_type (player_decay 0.3))"));
  PlayerType t;
  EXPECT_TRUE(readPlayerType(t, doc.top(), diags));
}

TEST(ParamIo, CommandLineAssignments) {
  ServerParam sp;
  PlayerParam pp;
  ParamDiagnostics diags;
  EXPECT_FALSE(applyParamArgument(sp, pp, "server::synch_mode=true", diags));
  EXPECT_FALSE(applyParamArgument(sp, pp, "server::half_time=10", diags));
  EXPECT_FALSE(applyParamArgument(sp, pp, "player::random_seed=7", diags));
  EXPECT_FALSE(applyParamArgument(sp, pp, "server::game_log_dir=/tmp/logs", diags));
  EXPECT_TRUE(sp.synch_mode);
  EXPECT_EQ(sp.halfTimeCycles(), 100);
  EXPECT_EQ(pp.random_seed, 7);
  EXPECT_EQ(sp.game_log_dir, "/tmp/logs");
  EXPECT_TRUE(applyParamArgument(sp, pp, "server::half_time=ten", diags));
  EXPECT_TRUE(applyParamArgument(sp, pp, "coach::x=1", diags));
  EXPECT_TRUE(applyParamArgument(sp, pp, "server::=1", diags));
  EXPECT_TRUE(applyParamArgument(sp, pp, "half_time=1", diags));
  EXPECT_TRUE(isParamArgument("server::a=1"));
  EXPECT_FALSE(isParamArgument("--seed"));
}

TEST(ParamIo, ConfFileWithCommentsAndErrorsByLine) {
  const std::string path = ::testing::TempDir() + "/params_test.conf";
  {
    std::ofstream f(path);
    f << "# a comment\n\nserver::ball_decay = 0.9  # trailing\nkick_rand = 0.2\nplayer::pt_max = 2\n";
  }
  ServerParam sp;
  PlayerParam pp;
  ParamDiagnostics diags;
  ASSERT_FALSE(loadParamFile(sp, pp, path, "server", diags));
  EXPECT_DOUBLE_EQ(sp.ball_decay, 0.9);
  EXPECT_DOUBLE_EQ(sp.kick_rand, 0.2);
  EXPECT_EQ(pp.pt_max, 2);
  {
    std::ofstream f(path);
    f << "server::ball_decay = 0.9\nserver::drop_ball_time = soon\n";
  }
  const auto err = loadParamFile(sp, pp, path, "server", diags);
  ASSERT_TRUE(err);
  EXPECT_NE(err->find(":2:"), std::string::npos) << *err;
  EXPECT_NE(err->find("drop_ball_time"), std::string::npos);
  EXPECT_TRUE(loadParamFile(sp, pp, path + ".missing", "server", diags));
  std::remove(path.c_str());
}

}  // namespace
}  // namespace pg
