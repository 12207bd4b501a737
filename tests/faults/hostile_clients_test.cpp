// Hostile clients against our server (scaled-down bench/faults/run_hostile.sh), all on loopback:
// - synch mode with a seed: 10,000 random datagrams, 1,000 bogus (init ...), datagrams of 8 KiB and of
//   0 bytes and an unconnected command flood during a game leave the honest players' game unchanged
//   (the same show records as without the attack);
// - real time: with the same attack plus a connected player flooding 1,000 commands per cycle and one
//   that connects and never sends, the server keeps its 100 ms cycle (median) for an observing player, stays
//   within bounded memory and answers with rcssserver's error messages;
// - the server binds 127.0.0.1 unless --host says otherwise.
#include <gtest/gtest.h>

#include <signal.h>

#include <fstream>
#include <regex>
#include <sstream>
#include <thread>

#include "fault_support.h"

namespace pg::faults {
namespace {

namespace fs = std::filesystem;
using std::chrono::milliseconds;
using std::chrono::seconds;

fs::path hostileScript() { return sourceDir() / "bench/faults/hostile_clients.py"; }

std::vector<std::string> hostileArgs(int port, const fs::path& out, std::vector<std::string> more) {
  std::vector<std::string> args{"/usr/bin/python3", hostileScript().string(), "--port", std::to_string(port), "--seed",
                                "4", "--out", out.string()};
  args.insert(args.end(), more.begin(), more.end());
  return args;
}

const std::vector<std::string> kDatagramAttack{"--random", "10000", "--bogus-inits", "1000", "--big", "100",
                                               "--empty", "100", "--unconnected-flood", "1000", "--bursts", "5"};

struct Game {
  std::optional<int> server_status;
  int clean_exits = 0;
  bool missed_cycle = false;  // the server waited out its 1250 ms for a slow player (a loaded machine)
  std::string shows;
};

// A 600-cycle synch game of 2 x 11 players; with `attack`, hostile_clients.py runs once all are in.
Game playGame(const fs::path& dir, bool attack) {
  fs::create_directories(dir);
  const int port = freeUdpPort();
  Game game;
  const pid_t server = spawn(synchServerArgs(port, dir, 30, 9), dir / "server.out");
  if (server <= 0) return game;
  std::this_thread::sleep_for(milliseconds(300));
  std::vector<pid_t> players = startTeam(port, "Alpha", "random", dir / "weights", 5, dir);
  const auto beta = startTeam(port, "Beta", "random", dir / "weights", 5, dir);
  players.insert(players.end(), beta.begin(), beta.end());
  pid_t hostile = -1;
  if (attack) {
    // Only once both teams have their names: a failed init with a new name would claim a free side.
    const auto deadline = Clock::now() + seconds(30);
    for (bool all = false; !all && Clock::now() < deadline; std::this_thread::sleep_for(milliseconds(20))) {
      all = readFile(dir / "Beta-11.out").find("connected as") != std::string::npos;
    }
    // Spread over 3 s: the game's 600 cycles take about as long, so the attack falls into the game.
    std::vector<std::string> datagrams = kDatagramAttack;
    datagrams.insert(datagrams.end(), {"--seconds", "3"});
    hostile = spawn(hostileArgs(port, dir / "hostile.txt", datagrams), dir / "hostile.out");
  }
  game.server_status = waitUntil(server, Clock::now() + seconds(150));
  if (!game.server_status) killAndReap(server);
  for (pid_t p : players) {
    const auto status = waitUntil(p, Clock::now() + seconds(10));
    if (!status) killAndReap(p);
    game.clean_exits += status && *status == 0 ? 1 : 0;
  }
  if (hostile > 0) {
    if (!waitUntil(hostile, Clock::now() + seconds(30))) killAndReap(hostile);
  }
  game.missed_cycle = readFile(dir / "server.out").find("missed a cycle") != std::string::npos;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() != ".rcg" || entry.path().filename() == "incomplete.rcg") continue;
    std::istringstream log(readFile(entry.path()));
    for (std::string line; std::getline(log, line);)
      if (line.rfind("(show ", 0) == 0) game.shows += line + "\n";
  }
  return game;
}

int hostileFigure(const std::string& report, const std::string& key) {
  std::smatch m;
  if (!std::regex_search(report, m, std::regex("(^|\n)" + key + " ([0-9]+)"))) return -1;
  return std::stoi(m[2].str());
}

TEST(HostileClients, TheHonestPlayersSynchGameIsUnchangedByTheAttack) {
  if (!programsBuilt({"soccer_server", "player"})) GTEST_SKIP() << "needs soccer_server and player";
  const fs::path dir = testDir("hostile_synch");
  // A player slower than the synch wait (1250 ms, a heavily loaded machine) changes a seeded game by
  // itself: such a pair says nothing about the attack and is played again (at most three pairs).
  Game quiet, attacked;
  for (int pair = 0; pair < 3; ++pair) {
    fs::remove_all(dir / "quiet"), fs::remove_all(dir / "attacked");
    quiet = playGame(dir / "quiet", false);
    attacked = playGame(dir / "attacked", true);
    if (!quiet.missed_cycle && !attacked.missed_cycle) break;
  }
  ASSERT_FALSE(quiet.missed_cycle || attacked.missed_cycle) << "no pair of games without a missed cycle: machine too busy";
  ASSERT_EQ(quiet.clean_exits, 22);
  ASSERT_EQ(attacked.clean_exits, 22);
  const std::string report = readFile(dir / "attacked" / "hostile.txt");
  EXPECT_EQ(hostileFigure(report, "sent_random"), 10000) << report;
  EXPECT_EQ(hostileFigure(report, "sent_bogus_inits"), 1000) << report;
  // The server was up and answering during the attack (many answers are lost in the attacker's own
  // receive buffer, which it reads only between sends, so the count depends on the machine's load:
  // 2649 in a clean-clone CI run at load 10 on 2026-12-17, more than 3000 on a quieter one).
  std::smatch m;
  ASSERT_TRUE(std::regex_search(report, m, std::regex(R"(reply ([0-9]+) \(error unknown_command\))"))) << report;
  EXPECT_GT(std::stoi(m[1].str()), 1000) << report;
  ASSERT_GT(std::count(quiet.shows.begin(), quiet.shows.end(), '\n'), 590);
  EXPECT_TRUE(quiet.shows == attacked.shows) << "the attack changed the game; logs in " << dir;
  if (!HasFailure()) fs::remove_all(dir);
}

long peakRssKb(pid_t pid) {
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  for (std::string line; std::getline(status, line);)
    if (line.rfind("VmHWM:", 0) == 0) return std::stol(line.substr(6));
  return -1;
}

TEST(HostileClients, ARealTimeServerKeepsItsCycleAndItsMemoryUnderAttack) {
  if (!programsBuilt({"soccer_server"})) GTEST_SKIP() << "needs soccer_server";
  const fs::path dir = testDir("hostile_realtime");
  const int port = freeUdpPort();
  const pid_t server = spawn({(binDir() / "soccer_server").string(), "server::port=" + std::to_string(port),
                              "server::coach_port=0", "server::olcoach_port=0", "server::synch_mode=false",
                              "server::game_logging=false", "server::text_logging=false"},
                             dir / "server.out");
  ASSERT_GT(server, 0);
  std::this_thread::sleep_for(milliseconds(300));
  std::vector<std::string> attack = kDatagramAttack;
  attack.insert(attack.end(), {"--observer", "Watch", "--flood-player", "Flood", "--flood-per-cycle", "1000",
                               "--silent-player", "Flood", "--seconds", "8"});
  const pid_t hostile = spawn(hostileArgs(port, dir / "hostile.txt", attack), dir / "hostile.out");
  const auto status = waitUntil(hostile, Clock::now() + seconds(40));
  if (!status) killAndReap(hostile);
  const long rss_kb = peakRssKb(server);
  ::kill(server, SIGTERM);
  if (!waitUntil(server, Clock::now() + seconds(10))) killAndReap(server);
  const std::string report = readFile(dir / "hostile.txt");
  ASSERT_EQ(status.value_or(-1), 0) << readFile(dir / "hostile.out");
  EXPECT_EQ(hostileFigure(report, "sent_random"), 10000) << report;
  EXPECT_GT(hostileFigure(report, "sent_flood_player"), 20 * 1000) << report;  // 1,000 per cycle for many cycles
  // The observer's sense_body comes every 100 ms (the median). The worst gap includes the observer's
  // own scheduling, so it is only bounded here by "no stall" (bench/faults/run_hostile.sh reports it;
  // on a machine loaded ten times beyond its cores it reached 1.4 s).
  EXPECT_GT(hostileFigure(report, "observer_sense_bodies"), 50) << report;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(report, m, std::regex(R"(observer_gap_ms_max ([0-9.]+))"))) << report;
  EXPECT_LT(std::stod(m[1].str()), 3000.0) << report;
  ASSERT_TRUE(std::regex_search(report, m, std::regex(R"(observer_gap_ms_median ([0-9.]+))"))) << report;
  EXPECT_NEAR(std::stod(m[1].str()), 100.0, 10.0) << report;
  EXPECT_GT(rss_kb, 0);
  EXPECT_LT(rss_kb, 100 * 1024) << "peak RSS " << rss_kb << " kB";
  // rcssserver's answers: a third team, a twelfth player or a bad version, a malformed init.
  EXPECT_NE(report.find("(error no_more_team)"), std::string::npos) << report;
  EXPECT_NE(report.find("(error illegal_command_form)"), std::string::npos) << report;
  EXPECT_NE(report.find("silent_player_init_reply '(init r 2"), std::string::npos) << report;
  if (!HasFailure()) fs::remove_all(dir);
}

// The local address of the UDP socket on `port` in /proc/net/udp (hex, e.g. "0100007F" = 127.0.0.1).
std::string boundAddress(int port) {
  std::ifstream table("/proc/net/udp");
  char wanted[8];
  std::snprintf(wanted, sizeof wanted, ":%04X", port);
  for (std::string line; std::getline(table, line);) {
    std::istringstream fields(line);
    std::string slot, local;
    fields >> slot >> local;
    if (local.size() > 5 && local.substr(local.size() - 5) == wanted) return local.substr(0, local.size() - 5);
  }
  return "";
}

TEST(ServerBinding, BindsLoopbackUnlessHostSaysOtherwise) {
  if (!programsBuilt({"soccer_server"})) GTEST_SKIP() << "needs soccer_server";
  const fs::path dir = testDir("binding");
  for (const auto& [host, expected] : {std::pair<std::string, std::string>{"", "0100007F"}, {"127.0.0.2", "0200007F"}}) {
    const int port = freeUdpPort();
    std::vector<std::string> args{(binDir() / "soccer_server").string(), "server::port=" + std::to_string(port),
                                  "server::coach_port=0", "server::olcoach_port=0", "server::game_logging=false",
                                  "server::text_logging=false"};
    if (!host.empty()) args.insert(args.end(), {"--host", host});
    const pid_t server = spawn(args, dir / "server.out");
    std::string bound;
    for (int i = 0; i < 100 && bound.empty(); ++i) {
      std::this_thread::sleep_for(milliseconds(30));
      bound = boundAddress(port);
    }
    ::kill(server, SIGTERM);
    if (!waitUntil(server, Clock::now() + seconds(10))) killAndReap(server);
    EXPECT_EQ(bound, expected) << "host '" << host << "', port " << port;
  }
  if (!HasFailure()) fs::remove_all(dir);
}

}  // namespace
}  // namespace pg::faults
