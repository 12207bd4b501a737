// One short game against the project's own server: build/bin/soccer_server in synch + auto mode on
// free ports, 2 x 11 build/bin/player. Checks that the game is played to the end and that the
// server prints its result line, that every player leaves cleanly, and that the same seeds give the
// same game however the connections are timed.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <netinet/in.h>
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
#include <vector>

extern char** environ;

namespace {

namespace fs = std::filesystem;

// A UDP port nobody uses right now (bound and released; a race with other programs is unlikely).
int freeUdpPort() {
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  addr.sin_port = 0;
  ::bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr);
  socklen_t len = sizeof addr;
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &len);
  ::close(fd);
  return ntohs(addr.sin_port);
}

pid_t spawn(const std::vector<std::string>& args, const fs::path& output) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, output.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = -1;
  if (posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ) != 0) pid = -1;
  posix_spawn_file_actions_destroy(&actions);
  return pid;
}

// Waits for `pid` until `deadline`; returns the exit status, or nullopt on timeout.
std::optional<int> waitUntil(pid_t pid, std::chrono::steady_clock::time_point deadline) {
  while (true) {
    int status = 0;
    const pid_t r = ::waitpid(pid, &status, WNOHANG);
    if (r == pid) return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    if (r < 0) return -1;
    if (std::chrono::steady_clock::now() >= deadline) return std::nullopt;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
}

std::string readFile(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

struct ShortGame {
  std::optional<int> server_status;
  int clean_exits = 0;
  std::string server_out;
  std::string shows;  // the (show ...) records of the game log
};

// A 200-cycle synch game of two teams of `player`s, the players started `gap` apart.
ShortGame playShortGame(const fs::path& dir, std::chrono::milliseconds gap) {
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

  // One seed per team: a player draws from seed + 7919 * its number, so two players that connect the
  // other way round (15 ms apart on a loaded machine) do not swap their random streams.
  std::vector<pid_t> players;
  for (const std::string team : {"Alpha", "Beta"}) {
    for (int unum = 1; unum <= 11; ++unum) {
      std::vector<std::string> args{(bin / "player").string(), "--host", "127.0.0.1", "--port", std::to_string(port),
                                    "--team", team, "--seed", team == "Alpha" ? "1" : "2", "--policy", "random",
                                    "--episode-log", "none", "--weights", (dir / "weights").string(),
                                    "--conf", (root / "conf/player.conf").string(),
                                    "--formations", (root / "conf/formations.conf").string(),
                                    "--learning-conf", (root / "conf/learning.conf").string(),
                                    "--server-timeout", "5"};
      if (unum == 1) args.push_back("--goalie");
      const fs::path out = dir / (team + "-" + std::to_string(unum) + ".out");
      players.push_back(spawn(args, out));
      // The server numbers players in connection order: the next one starts once this one has its
      // number (a field player could overtake the goalkeeper on a loaded machine), then after `gap`.
      const auto connect_limit = std::chrono::steady_clock::now() + std::chrono::seconds(10);
      while (std::chrono::steady_clock::now() < connect_limit && readFile(out).find("connected as") == std::string::npos)
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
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

}  // namespace
