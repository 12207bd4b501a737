// Whole games through UDP: 22 scripted clients in synch + auto mode play a short game that ends with
// time_over and a RESULT line; the same seed and the same clients give the same game log.
#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <fstream>

#include "server/log/rcg_reader.h"
#include "server/net/scripted_players.h"
#include "test_server.h"

namespace pg::server {
namespace {

using namespace std::chrono_literals;
using testing::TestServer;

// Deterministic commands: one forward of each team kicks off and keeps kicking; the others run about.
// They depend on the game time only, never on how many think phases a player saw: before the
// kick-off that number depends on when it connected relative to the server's pre-game phases (a
// matter of wall-clock timing, e.g. on a loaded machine), so the players only move while the clock
// stands at 0.
std::string script(const ScriptedPlayer& p, int think) {
  if (think == 0) {
    if (p.unum == 10) return "(move -0.6 0)";
    return "(move " + std::to_string(-5 - 3 * p.unum) + " " + std::to_string(-20 + 4 * p.unum) + ")";
  }
  const int time = p.last_sense_body.size() > 12 ? std::atoi(p.last_sense_body.c_str() + 12) : 0;
  if (time == 0) return "";
  // Kick only from cycle 3 on, so that the kick-off mode is recorded before play_on.
  if (p.unum == 10 && time >= 3)
    return time % 3 == 0 ? "(dash 70)" : "(kick 60 " + std::to_string((time * 37) % 90 - 45) + ")";
  switch ((time + p.unum) % 4) {
    case 0: return "(dash 100)";
    case 1: return "(turn " + std::to_string(15 * p.unum - 80) + ")";
    case 2: return "(dash 60 " + std::to_string(10 * p.unum) + ")(turn_neck 20)";
    default: return time >= 3 ? "(kick 80 10)" : "(turn 5)";
  }
}

struct GameRun {
  std::string out;
  std::string rcg_path;
  int exit_code = 0;
  long thinks = 0;
  long sees = 0, errors = 0;
};

// `version`: the protocol version of all 22 clients. `beta11_extra`: more for Beta 11 to send each
// think phase, in datagrams of their own (lines), before its script and (done).
GameRun playGame(const std::filesystem::path& dir, std::uint64_t seed, int version = 19,
                 const std::function<std::string(int think)>& beta11_extra = {}) {
  std::filesystem::create_directories(dir);
  TestServer server({"server::synch_mode=true", "server::auto_mode=true", "server::half_time=10",
                     "server::nr_extra_halfs=0", "server::penalty_shoot_outs=false", "server::kick_off_wait=5",
                     "server::connect_wait=1000",
                     "server::game_over_wait=3", "server::game_logging=true", "server::game_log_dated=false",
                     "server::game_log_dir=" + dir.string(), "--seed", std::to_string(seed), "--pregame-pause-ms",
                     "100"});
  ScriptedPlayers players;
  if (auto e = players.connect(server.port(), "Alpha", 11, version)) ADD_FAILURE() << *e;
  if (auto e = players.connect(server.port(), "Beta", 11, version)) ADD_FAILURE() << *e;
  GameRun run;
  run.thinks = players.serve(
      [&](const ScriptedPlayer& p, int think) {
        if (beta11_extra && p.side == 'r' && p.unum == 11) return beta11_extra(think) + "\n" + script(p, think);
        return script(p, think);
      },
      400ms);
  server.join();
  run.out = server.out();
  run.exit_code = server.exitCode();
  run.rcg_path = server.app().finalGameLog();
  for (const auto& p : players.players()) {
    if (beta11_extra && p->side == 'r' && p->unum == 11) continue;
    run.sees += p->sees;
    run.errors += p->errors;
  }
  return run;
}

std::vector<std::string> linesWithoutMessages(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> out;
  // The result message carries the wall-clock date and server_param the log directory.
  for (std::string line; std::getline(in, line);)
    if (line.rfind("(msg ", 0) != 0 && line.rfind("(server_param ", 0) != 0) out.push_back(line);
  return out;
}

class GameTest : public ::testing::Test {
 protected:
  void TearDown() override { std::filesystem::remove_all(root_); }
  std::filesystem::path root_ = std::filesystem::temp_directory_path() / ("pg_game_" + std::to_string(::getpid()));
};

TEST_F(GameTest, ShortGameWith22ClientsEndsWithTimeOverAndAResult) {
  const GameRun run = playGame(root_ / "a", 11);
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_NE(run.out.find("RESULT Alpha "), std::string::npos) << run.out;
  EXPECT_NE(run.out.find(" Beta\n"), std::string::npos) << run.out;
  EXPECT_GE(run.thinks, 22L * 200);
  std::string error;
  const auto log = readRcg(run.rcg_path, &error);
  ASSERT_TRUE(log) << error;
  ASSERT_FALSE(log->playmodes.empty());
  EXPECT_EQ(log->playmodes.front(), (std::pair<int, std::string>{1, "kick_off_l"}));
  EXPECT_EQ(log->playmodes.back(), (std::pair<int, std::string>{200, "time_over"}));
  EXPECT_GE(log->shows.size(), 199u);
  EXPECT_EQ(log->shows.back().time, 200);
  ASSERT_FALSE(log->teams.empty());
  const TeamRecord& final_score = log->teams.back();
  const std::string result = "RESULT Alpha " + std::to_string(final_score.left_score) + " " +
                             std::to_string(final_score.right_score) + " Beta";
  EXPECT_NE(run.out.find(result), std::string::npos) << run.out;
  // The file name carries the score, as rcssserver names it.
  EXPECT_EQ(std::filesystem::path(run.rcg_path).filename().string(),
            "Alpha_" + std::to_string(final_score.left_score) + "-vs-Beta_" + std::to_string(final_score.right_score) +
                ".rcg");
  // The ball was played: the forward's kicks moved it.
  bool ball_moved = false;
  for (const ShowFrame& f : log->shows) ball_moved = ball_moved || f.bx != 0.0 || f.by != 0.0;
  EXPECT_TRUE(ball_moved);
}

TEST_F(GameTest, SameSeedAndSameClientsGiveTheSameGameLog) {
  const GameRun a = playGame(root_ / "a", 5);
  const GameRun b = playGame(root_ / "b", 5);
  const auto la = linesWithoutMessages(a.rcg_path), lb = linesWithoutMessages(b.rcg_path);
  ASSERT_GT(la.size(), 200u);
  ASSERT_EQ(la.size(), lb.size());
  for (std::size_t i = 0; i < la.size(); ++i) ASSERT_EQ(la[i], lb[i]) << "line " << i + 1;
  const GameRun c = playGame(root_ / "c", 6);
  EXPECT_NE(linesWithoutMessages(c.rcg_path), la) << "a different seed should give a different game";
}

// Issue 22: a short game of version 9 clients (what UvA Trilearn Base 2003 speaks). They have no
// synch see: their sees come on rcssserver's visual ticks, two in three cycles with the normal view.
TEST_F(GameTest, ShortGameOfVersion9ClientsRepeatsWithTheSameSeed) {
  const GameRun a = playGame(root_ / "v9a", 7, 9);
  EXPECT_EQ(a.exit_code, 0);
  EXPECT_NE(a.out.find("RESULT Alpha "), std::string::npos) << a.out;
  EXPECT_EQ(a.errors, 0);
  EXPECT_GE(a.sees, 22L * 200 * 2 / 3);
  EXPECT_LE(a.sees, 22L * 260 * 2 / 3);
  std::string error;
  const auto log = readRcg(a.rcg_path, &error);
  ASSERT_TRUE(log) << error;
  ASSERT_FALSE(log->playmodes.empty());
  EXPECT_EQ(log->playmodes.back(), (std::pair<int, std::string>{200, "time_over"}));
  bool ball_moved = false;
  for (const ShowFrame& f : log->shows) ball_moved = ball_moved || f.bx != 0.0 || f.by != 0.0;
  EXPECT_TRUE(ball_moved);
  const GameRun b = playGame(root_ / "v9b", 7, 9);
  EXPECT_EQ(linesWithoutMessages(a.rcg_path), linesWithoutMessages(b.rcg_path));
}

// The hostile-client case for an old client: Beta 11 speaks version 9 and sends malformed and
// truncated commands every think phase, in datagrams of their own. It is answered with errors, and
// the game is the one its honest twin plays.
TEST_F(GameTest, AHostileVersion9ClientDoesNotChangeTheOthersGame) {
  const GameRun honest = playGame(root_ / "honest", 8, 9);
  const GameRun hostile = playGame(root_ / "hostile", 8, 9, [](int think) {
    static const char* kBad[] = {"(dash", "(turn abc)", "(kick 10)", "(move 1 2 3 4)", "((dash 10))", "dash 100)",
                                 "(catch)", "(change_view wide x)", "(say)", "(fly 3)", "(tackle", "(init Beta (version 9))"};
    return std::string(kBad[think % 12]) + "\n" + kBad[(think + 5) % 12];
  });
  EXPECT_EQ(hostile.exit_code, 0);
  EXPECT_EQ(hostile.errors, 0);  // the other 21 players
  EXPECT_NE(hostile.out.find("RESULT Alpha "), std::string::npos) << hostile.out;
  EXPECT_EQ(linesWithoutMessages(honest.rcg_path), linesWithoutMessages(hostile.rcg_path));
}

// A drawn game with penalty_shoot_outs on: the clients only (move) and (done), so every penalty is
// missed after pen_ready_wait; with one regular kick each and no extra kicks the shoot-out ends with
// penalty_draw after three kicks (rcssserver stops when more than 2 * (nr + extra) were taken).
TEST_F(GameTest, DrawnGameGoesToPenaltiesWithTheirScoreInTheLogAndItsName) {
  const auto dir = root_ / "pen";
  std::filesystem::create_directories(dir);
  TestServer server({"server::synch_mode=true", "server::auto_mode=true", "server::half_time=2",
                     "server::nr_extra_halfs=0", "server::penalty_shoot_outs=true", "server::pen_nr_kicks=1",
                     "server::pen_max_extra_kicks=0", "server::pen_setup_wait=5", "server::pen_ready_wait=3",
                     "server::kick_off_wait=2", "server::connect_wait=1000", "server::game_over_wait=2",
                     "server::game_logging=true", "server::game_log_dated=false", "server::game_log_dir=" + dir.string(),
                     "--seed", "3", "--pregame-pause-ms", "100"});
  ScriptedPlayers players;
  if (auto e = players.connect(server.port(), "Alpha", 11)) ADD_FAILURE() << *e;
  if (auto e = players.connect(server.port(), "Beta", 11)) ADD_FAILURE() << *e;
  players.serve([&](const ScriptedPlayer& p, int think) { return think == 0 ? "(move " + std::to_string(-5 - 3 * p.unum) + " 0)" : std::string(); },
                400ms);
  server.join();
  EXPECT_EQ(server.exitCode(), 0);
  EXPECT_NE(server.out().find("RESULT Alpha 0 0 Beta"), std::string::npos) << server.out();
  const std::string path = server.app().finalGameLog();
  EXPECT_EQ(std::filesystem::path(path).filename().string(), "Alpha_0_0-vs-Beta_0_0.rcg");
  std::ifstream in(path);
  std::vector<std::string> modes, teams;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("(playmode ", 0) == 0) modes.push_back(line.substr(line.find(' ', 10) + 1));
    if (line.rfind("(team ", 0) == 0) teams.push_back(line);
  }
  for (const char* m : {"penalty_setup_l)", "penalty_ready_l)", "penalty_miss_l)", "penalty_setup_r)", "penalty_miss_r)"})
    EXPECT_NE(std::find(modes.begin(), modes.end(), m), modes.end()) << m;
  ASSERT_FALSE(modes.empty());
  EXPECT_EQ(modes.back(), "time_over)");
  ASSERT_FALSE(teams.empty());
  // (team T L R 0 0 PEN_SCORE_L PEN_MISS_L PEN_SCORE_R PEN_MISS_R): three misses, two by the first kicker.
  const std::string& last = teams.back();
  EXPECT_TRUE(last.ends_with(" 0 0 0 2 0 1)") || last.ends_with(" 0 0 0 1 0 2)")) << last;
}

}  // namespace
}  // namespace pg::server
