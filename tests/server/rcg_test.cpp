#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "common/params/param_io.h"
#include "server/log/rcg_reader.h"
#include "server/log/rcg_writer.h"
#include "server/log/show_frame.h"
#include "inflated.h"

namespace pg::server {
namespace {

const std::string kFixture = std::string(PASSGRAD_TEST_DATA_DIR) + "/rcssserver-19/agent2d-600-cycles.rcg";

TEST(RcgReader, ReadsTheRealServerLog) {
  std::string error;
  const auto log = readRcg(kFixture, &error);
  ASSERT_TRUE(log) << error;
  EXPECT_EQ(log->version, 6);
  EXPECT_EQ(log->shows.size(), 649u);
  EXPECT_EQ(log->player_types.size(), 18u);
  ASSERT_FALSE(log->teams.empty());
  const TeamRecord& last = log->teams.back();
  EXPECT_EQ(last.time, 600);
  EXPECT_EQ(last.left, "HB_left");
  EXPECT_EQ(last.right, "HB_right");
  EXPECT_EQ(last.left_score, 0);
  EXPECT_EQ(last.right_score, 1);
  EXPECT_EQ(log->playmodes.front(), (std::pair<int, std::string>{1, "kick_off_l"}));
  EXPECT_EQ(log->playmodes.back(), (std::pair<int, std::string>{600, "time_over"}));
  EXPECT_EQ(log->shows.back().time, 600);
  EXPECT_EQ(log->shows.front().players[0].state, 0x9u);  // goalie, standing
}

TEST(RcgWriter, EveryShowLineRoundTripsByteForByte) {
  std::string error;
  const auto log = readRcg(kFixture, &error, /*keep_show_lines=*/true);
  ASSERT_TRUE(log) << error;
  MessageBuffer out;
  for (std::size_t i = 0; i < log->shows.size(); ++i) {
    out.clear();
    formatShow(log->shows[i], 6, out);
    ASSERT_EQ(out.view(), log->show_lines[i]) << "show #" << i;
  }
}

TEST(RcgWriter, HeaderMatchesTheRealServerLayout) {
  std::string error;
  const auto log = readRcg(kFixture, &error);
  ASSERT_TRUE(log) << error;
  // Re-read the logged parameters and serialise them again: same text, 202 entries.
  ServerParam sp;
  PlayerParam pp;
  sexp::Document doc;
  ParamDiagnostics diags;
  ASSERT_FALSE(doc.parse(log->server_param));
  ASSERT_FALSE(readServerParam(sp, doc.top(), diags));
  EXPECT_EQ(serializeServerParamForLog(sp), log->server_param);
  EXPECT_EQ(doc.top().size(), 203u);
  ASSERT_FALSE(doc.parse(log->player_param));
  ASSERT_FALSE(readPlayerParam(pp, doc.top(), diags));
  EXPECT_EQ(serializePlayerParam(pp, 999), log->player_param);
}

TEST(RcgWriter, WritesAGameAndRenamesItWithTheScore) {
  const auto dir = std::filesystem::temp_directory_path() / ("pg_rcg_" + std::to_string(::getpid()));
  ServerParam sp;
  sp.game_log_dir = dir.string();  // does not exist yet: the writer creates it
  sp.game_log_dated = false;
  PlayerParam pp;
  const std::vector<PlayerType> types(18, PlayerType::fromServerParam(sp));
  WorldState world;
  world.game.team_names = {"Alpha", "Beta"};
  for (int i = 0; i < kMaxPlayers; ++i) world.players[static_cast<std::size_t>(i)].id = PlayerId::fromIndex(i);
  world.players[0].enabled = world.players[0].connected = true;
  world.players[0].goalie = true;
  RcgWriter writer(sp, 0);
  ASSERT_FALSE(writer.open(pp, types));
  writer.recordStep(world);  // before_kick_off: not written
  world.game.play_mode = PlayMode::KickOffLeft;
  world.game.time = 1;
  writer.recordStep(world);
  world.game.play_mode = PlayMode::PlayOn;
  world.game.time = 2;
  world.game.score = {2, 1};
  writer.recordStep(world);
  const std::string path = writer.finish(world);
  EXPECT_EQ(path, dir.string() + "/Alpha_2-vs-Beta_1.rcg");
  std::string error;
  const auto log = readRcg(path, &error);
  ASSERT_TRUE(log) << error;
  EXPECT_EQ(log->shows.size(), 2u);
  EXPECT_EQ(log->playmodes.size(), 2u);
  ASSERT_EQ(log->teams.size(), 3u);
  EXPECT_EQ(log->teams.back().left_score, 2);
  ASSERT_EQ(log->messages.size(), 1u);
  EXPECT_NE(log->messages[0].find("Alpha_2-vs-Beta_1)\")"), std::string::npos);
  EXPECT_EQ(log->shows[0].players[0].state, 0x9u);
  EXPECT_EQ(log->shows[0].players[1].state, 0u);
  std::filesystem::remove_all(dir);
}

using test::inflated;

std::string writeShortGame(const ServerParam& sp, WorldState world) {
  PlayerParam pp;
  const std::vector<PlayerType> types(18, PlayerType::fromServerParam(sp));
  RcgWriter writer(sp, 0);
  if (writer.open(pp, types)) return {};
  for (int t = 1; t <= 50; ++t) {
    world.game.play_mode = t == 1 ? PlayMode::KickOffLeft : PlayMode::PlayOn;
    world.game.time = t;
    world.ball.pos = Vec2(0.5 * t, -0.25 * t);
    world.game.score = {t / 20, 0};
    writer.recordStep(world);
  }
  EXPECT_EQ(writer.lastShowCycle(), 50);
  return writer.finish(world);
}

TEST(RcgWriter, GameLogCompressionWritesTheSameTextGzipped) {
  const auto dir = std::filesystem::temp_directory_path() / ("pg_rcg_gz_" + std::to_string(::getpid()));
  ServerParam sp;
  sp.game_log_dir = dir.string();
  sp.game_log_dated = false;
  WorldState world;
  world.game.team_names = {"Alpha", "Beta"};
  for (int i = 0; i < kMaxPlayers; ++i) world.players[static_cast<std::size_t>(i)].id = PlayerId::fromIndex(i);
  world.players[0].enabled = world.players[0].connected = true;
  const std::string plain = writeShortGame(sp, world);
  EXPECT_EQ(plain, dir.string() + "/Alpha_2-vs-Beta_0.rcg");
  sp.game_log_compression = 1;
  const std::string gzipped = writeShortGame(sp, world);
  EXPECT_EQ(gzipped, dir.string() + "/Alpha_2-vs-Beta_0.rcg.gz");
  std::ifstream raw(gzipped, std::ios::binary);
  unsigned char magic[2] = {0, 0};
  raw.read(reinterpret_cast<char*>(magic), 2);
  EXPECT_EQ(magic[0], 0x1f);  // a gzip file
  EXPECT_EQ(magic[1], 0x8b);
  const std::string text = inflated(plain).value_or("");
  ASSERT_GT(text.size(), 10000u);
  // Only the logged game_log_compression differs.
  std::string expected = text;
  const std::string from = "(game_log_compression 0)", to = "(game_log_compression 1)";
  ASSERT_NE(expected.find(from), std::string::npos);
  expected.replace(expected.find(from), from.size(), to);
  EXPECT_TRUE(inflated(gzipped) == expected);
  EXPECT_LT(std::filesystem::file_size(gzipped), text.size() / 3);
  std::filesystem::remove_all(dir);
}

TEST(RcgWriter, FormatsTheTeamRecordAsTheLogHasIt) {
  GameState g;
  g.time = 6000;
  g.team_names = {"Alpha", ""};
  g.score = {3, 1};
  MessageBuffer out;
  formatTeamRecord(g, out);
  EXPECT_EQ(out.view(), "(team 6000 Alpha null 3 1)");
}

}  // namespace
}  // namespace pg::server
