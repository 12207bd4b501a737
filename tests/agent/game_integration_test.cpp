// One short game against the project's own server: build/bin/soccer_server in synch + auto mode on
// free ports, 2 x 11 build/bin/player. Checks that the game is played to the end and that the
// server prints its result line, that every player leaves cleanly, and that the same seeds give the
// same game however the connections are timed.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <optional>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <tuple>
#include <utility>
#include <vector>

#include "../faults/fault_support.h"


namespace {

namespace fs = std::filesystem;

using pg::faults::freeUdpPort;
using pg::faults::readFile;
using pg::faults::spawn;
using pg::faults::waitUntil;

struct ShortGame {
  std::optional<int> server_status;
  int clean_exits = 0;
  std::string server_out;
  std::string shows;  // the (show ...) records of the game log
};

// A 200-cycle synch game of two teams of `player`s, each player started `gap` after the one before
// has connected.
ShortGame playShortGame(const fs::path& dir, std::chrono::milliseconds gap, const std::string& profile = "uva2003",
                        const std::vector<std::string>& extra_args = {}) {
  const fs::path bin = PASSGRAD_BIN_DIR;
  const fs::path root = PASSGRAD_SOURCE_DIR;
  fs::create_directories(dir);
  const int port = freeUdpPort(), coach = freeUdpPort(), olcoach = freeUdpPort();
  const auto p = [](const char* name, const std::string& v) { return std::string("server::") + name + "=" + v; };
  const pid_t server = spawn({(bin / "soccer_server").string(), p("port", std::to_string(port)),
                              p("coach_port", std::to_string(coach)), p("olcoach_port", std::to_string(olcoach)),
                              p("synch_mode", "true"), p("auto_mode", "true"), p("half_time", "10"),
                              p("nr_extra_halfs", "0"), p("penalty_shoot_outs", "0"), p("kick_off_wait", "10"),
                              p("game_over_wait", "10"), p("game_logging", "true"),
                              p("game_log_dir", dir.string()), p("text_logging", "false"), "--seed", "3"},
                             dir / "server.out");
  ShortGame game;
  if (server <= 0) return game;
  std::this_thread::sleep_for(std::chrono::milliseconds(300));

  // One seed per team: a player draws from seed + 7919 * its uniform number, so the game does not
  // depend on which of two players started close together connects first.
  std::vector<pid_t> players;
  for (const std::string team : {"Alpha", "Beta"}) {
    for (int unum = 1; unum <= 11; ++unum) {
      std::vector<std::string> args{(bin / "player").string(), "--host", "127.0.0.1", "--port", std::to_string(port),
                                    "--team", team, "--seed", team == "Alpha" ? "11" : "12", "--policy", "random",
                                    "--episode-log", "none", "--weights", (dir / "weights").string(),
                                    "--conf", (root / "conf/player.conf").string(), "--profile", profile,
                                    "--learning-conf", (root / "conf/learning.conf").string(),
                                    "--server-timeout", "5"};
      if (unum == 1) args.push_back("--goalie");
      args.insert(args.end(), extra_args.begin(), extra_args.end());
      const fs::path output = dir / (team + "-" + std::to_string(unum) + ".out");
      players.push_back(spawn(args, output));
      // The numbers follow the connection order: on a loaded machine a fixed gap alone may let a later
      // player connect first (the goalie then gets another number), so wait for "connected as" too.
      const auto limit = std::chrono::steady_clock::now() + std::chrono::seconds(10);
      while (readFile(output).find("connected as") == std::string::npos && std::chrono::steady_clock::now() < limit)
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
      std::this_thread::sleep_for(gap);
    }
  }

  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  game.server_status = waitUntil(server, deadline);
  if (!game.server_status) ::kill(server, SIGKILL), ::waitpid(server, nullptr, 0);
  for (pid_t pid : players) {
    if (pid <= 0) continue;
    const auto status = waitUntil(pid, std::chrono::steady_clock::now() + std::chrono::seconds(10));
    if (!status) ::kill(pid, SIGKILL), ::waitpid(pid, nullptr, 0);
    game.clean_exits += status && *status == 0 ? 1 : 0;
  }
  game.server_out = readFile(dir / "server.out");
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() != ".rcg") continue;
    std::istringstream log(readFile(entry.path()));
    for (std::string line; std::getline(log, line);)
      if (line.rfind("(show ", 0) == 0) game.shows += line + "\n";
  }
  return game;
}

bool programsBuilt() {
  const fs::path bin = PASSGRAD_BIN_DIR;
  return fs::exists(bin / "soccer_server") && fs::exists(bin / "player");
}

fs::path testDir(const std::string& name) {
  return fs::temp_directory_path() / ("pg_game_test_" + name + "_" + std::to_string(::getpid()));
}

TEST(GameIntegration, TwoTeamsPlayAShortSynchGameToTheEnd) {
  if (!programsBuilt()) GTEST_SKIP() << "needs build/bin/soccer_server and build/bin/player";
  const fs::path dir = testDir("end");
  const ShortGame game = playShortGame(dir, std::chrono::milliseconds(60));
  ASSERT_TRUE(game.server_status.has_value()) << "server did not finish in time:\n" << game.server_out;
  EXPECT_EQ(*game.server_status, 0) << game.server_out;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(game.server_out, m, std::regex(R"(RESULT (\S+) (\d+) (\d+) (\S+))")))
      << game.server_out;
  EXPECT_EQ(m[1].str(), "Alpha");
  EXPECT_EQ(m[4].str(), "Beta");
  EXPECT_EQ(game.clean_exits, 22) << "player output in " << dir;
  if (!HasFailure()) fs::remove_all(dir);
}

// Where left player `unum` stood in the first show record (the server holds the game before the
// kick-off, so it is the first cycle after it: at most a step from the kick-off position).
std::optional<std::pair<double, double>> kickOffPosition(const std::string& shows, int unum) {
  std::istringstream in(shows);
  const std::regex player("\\(\\(l " + std::to_string(unum) + "\\) \\S+ \\S+ (\\S+) (\\S+)");
  std::string line;
  std::smatch m;
  if (std::getline(in, line) && std::regex_search(line, m, player)) return std::pair(std::stod(m[1]), std::stod(m[2]));
  return std::nullopt;
}

// Both base-team profiles play a short game to the end, each from its own formation.
TEST(GameIntegration, EachProfilePlaysAShortGameInItsFormation) {
  if (!programsBuilt()) GTEST_SKIP() << "needs build/bin/soccer_server and build/bin/player";
  // Midfielder 6's kick-off position: UvA's FT_INITIAL (-8, 0), ours (-18, -20).
  for (const auto& [profile, x, y] : {std::tuple{std::string("uva2003"), -8.0, 0.0},
                                      std::tuple{std::string("passgrad"), -18.0, -20.0}}) {
    SCOPED_TRACE(profile);
    const fs::path dir = testDir("profile_" + profile);
    const ShortGame game = playShortGame(dir, std::chrono::milliseconds(15), profile);
    ASSERT_TRUE(game.server_status.has_value()) << game.server_out;
    EXPECT_EQ(*game.server_status, 0) << game.server_out;
    EXPECT_EQ(game.clean_exits, 22) << "player output in " << dir;
    const auto six = kickOffPosition(game.shows, 6);
    ASSERT_TRUE(six.has_value()) << "no show record in " << dir;
    EXPECT_NEAR(six->first, x, 1.2);
    EXPECT_NEAR(six->second, y, 1.2);
    EXPECT_GT(std::count(game.shows.begin(), game.shows.end(), '\n'), 190);
    if (!HasFailure()) fs::remove_all(dir);
  }
}

// The same seeds give the same game, however the players' connections are spread in time.
TEST(GameIntegration, TheSameSeedsGiveTheSameGameWhateverTheConnectionTiming) {
  if (!programsBuilt()) GTEST_SKIP() << "needs build/bin/soccer_server and build/bin/player";
  const fs::path first_dir = testDir("same_a"), second_dir = testDir("same_b");
  const ShortGame first = playShortGame(first_dir, std::chrono::milliseconds(60));
  const ShortGame second = playShortGame(second_dir, std::chrono::milliseconds(15));
  ASSERT_EQ(first.clean_exits, 22);
  ASSERT_EQ(second.clean_exits, 22);
  ASSERT_GT(std::count(first.shows.begin(), first.shows.end(), '\n'), 190) << "game logs in " << first_dir;
  EXPECT_TRUE(first.shows == second.shows) << "the games differ; logs in " << first_dir << " and " << second_dir;
  if (!HasFailure()) fs::remove_all(first_dir), fs::remove_all(second_dir);
}

// UvA's own team (profile uva2003-demeer5): no pass learners, so nobody passes, midfielders
// included; whoever has the ball kicks it at a goal corner. Read from the players' debug logs, which
// name each cycle's intent.
TEST(GameIntegration, UvaDeMeer5PlaysAShortGameInWhichNoMidfielderPasses) {
  if (!programsBuilt()) GTEST_SKIP() << "needs build/bin/soccer_server and build/bin/player";
  const fs::path dir = testDir("demeer5");
  const ShortGame game = playShortGame(dir, std::chrono::milliseconds(15), "uva2003-demeer5",
                                       {"--log-level", "debug", "--log-dir", (dir / "logs").string()});
  ASSERT_TRUE(game.server_status.has_value()) << game.server_out;
  EXPECT_EQ(*game.server_status, 0) << game.server_out;
  EXPECT_EQ(game.clean_exits, 22) << "player output in " << dir;
  EXPECT_GT(std::count(game.shows.begin(), game.shows.end(), '\n'), 190);
  int passes = 0, shots = 0, midfielder_shots = 0, decisions = 0;
  for (const std::string team : {"Alpha", "Beta"}) {
    for (int unum = 1; unum <= 11; ++unum) {
      std::istringstream log(readFile(dir / "logs" / (team + "-" + std::to_string(unum) + ".log")));
      for (std::string line; std::getline(log, line);) {
        if (line.find(" -> ") == std::string::npos) continue;
        ++decisions;
        if (line.find(" pass -> ") != std::string::npos || line.find(" dribble -> ") != std::string::npos) ++passes;
        if (line.find(" shoot -> (kick ") != std::string::npos) {
          ++shots;
          if (unum >= 6 && unum <= 9) ++midfielder_shots;
        }
      }
    }
  }
  EXPECT_GT(decisions, 22 * 150) << "debug logs in " << dir / "logs";
  EXPECT_EQ(passes, 0);
  EXPECT_GT(shots, 0);
  EXPECT_GT(midfielder_shots, 0) << "the midfielders never had the ball: the test shows nothing";
  // Player 6 stands at UvA's FT_INITIAL spot (-8, 0) at the kick-off, as in profile uva2003.
  const auto six = kickOffPosition(game.shows, 6);
  ASSERT_TRUE(six.has_value());
  EXPECT_NEAR(six->first, -8.0, 1.2);
  EXPECT_NEAR(six->second, 0.0, 1.2);
  if (!HasFailure()) fs::remove_all(dir);
}

}  // namespace
