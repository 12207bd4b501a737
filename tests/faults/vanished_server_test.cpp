// The server gone in the middle of a game: killed (SIGKILL), or silent for 10 s (SIGSTOP, SIGCONT)
// and back. Scaled-down versions of the full runs (a 600-cycle synch game of 2 x 11 players):
// - killed: every player exits within 6 s (code 3), saying that the server stopped answering, and the learning
//   midfielders' weights files are whole;
// - silent 10 s with the default server-timeout (5 s): the same (the players do not wait);
// - silent 10 s with --server-timeout 15: the players wait, then play the game to its end.
#include <gtest/gtest.h>

#include <signal.h>

#include <thread>

#include "fault_support.h"
#include "learning/weights_store.h"

namespace pg::faults {
namespace {

namespace fs = std::filesystem;
using std::chrono::milliseconds;
using std::chrono::seconds;

constexpr int kTeamSize = 11;
constexpr int kMidfielders[] = {6, 7, 8, 9};  // conf/formations.conf

struct RunningGame {
  explicit RunningGame(fs::path folder) : dir(std::move(folder)) {}
  RunningGame(const RunningGame&) = delete;
  RunningGame& operator=(const RunningGame&) = delete;
  fs::path dir;
  pid_t server = -1;
  std::vector<pid_t> players;
  ~RunningGame() {
    for (pid_t p : players) killAndReap(p);
    killAndReap(server);
  }
};

// Starts the server and two teams (Alpha learns, Beta passes at random); returns once the game has
// played `cycles` cycles (show records in the running game log).
void startGame(RunningGame& game, double server_timeout_s, int cycles) {
  const int port = freeUdpPort();
  game.server = spawn(synchServerArgs(port, game.dir, 30, 5), game.dir / "server.out");
  ASSERT_GT(game.server, 0);
  std::this_thread::sleep_for(milliseconds(300));
  for (const std::string team : {"Alpha", "Beta"}) {
    const auto pids = startTeam(port, team, team == "Alpha" ? "learn" : "random", game.dir / ("weights-" + team),
                                server_timeout_s, game.dir);
    game.players.insert(game.players.end(), pids.begin(), pids.end());
  }
  ASSERT_TRUE(waitForLines(game.dir / "incomplete.rcg", "(show ", cycles, Clock::now() + seconds(60)))
      << "the game did not get going; see " << game.dir;
}

// Every player ends within `limit` of now, with exit code `code` and `message` in its output.
void expectPlayersLeaveWithin(RunningGame& game, Clock::duration limit, int code, const std::string& message) {
  const auto deadline = Clock::now() + limit;
  for (std::size_t i = 0; i < game.players.size(); ++i) {
    const auto status = waitUntil(game.players[i], deadline);
    const std::string name = (i < kTeamSize ? "Alpha-" : "Beta-") + std::to_string(i % kTeamSize + 1);
    EXPECT_TRUE(status.has_value()) << name << " still runs after the limit";
    if (!status) continue;
    game.players[i] = -1;
    EXPECT_EQ(*status, code) << name;
    EXPECT_NE(readFile(game.dir / (name + ".out")).find(message), std::string::npos)
        << name << " did not say '" << message << "':\n" << readFile(game.dir / (name + ".out"));
  }
}

void expectWholeWeights(const fs::path& weights) {
  for (int unum : kMidfielders) {
    const fs::path file = learning::weightsPath(weights, unum);
    ASSERT_TRUE(fs::exists(file)) << file;
    EXPECT_NO_THROW({
      const auto record = learning::loadWeights(file, unum);
      EXPECT_TRUE(record.has_value());
    }) << file;
    // An atomic write leaves no temporary file behind.
    for (const auto& entry : fs::directory_iterator(weights))
      EXPECT_EQ(entry.path().extension(), ".weights") << "left over: " << entry.path();
  }
}

const char* kStoppedAnswering = "the server stopped answering";
constexpr int kExitServerLost = 3;  // the player's exit code then (src/agent/README.md)

TEST(VanishedServer, KilledMidGameEveryPlayerExitsWithin6sAndTheWeightsAreWhole) {
  if (!programsBuilt({"soccer_server", "player"})) GTEST_SKIP() << "needs soccer_server and player";
  RunningGame game(testDir("killed"));
  startGame(game, 5, 150);
  ::kill(game.server, SIGKILL);
  killAndReap(game.server);
  game.server = -1;
  expectPlayersLeaveWithin(game, seconds(6), kExitServerLost, kStoppedAnswering);
  expectWholeWeights(game.dir / "weights-Alpha");
  if (!HasFailure()) fs::remove_all(game.dir);
}

TEST(VanishedServer, SilentFor10sThePlayersLeaveAfter5s) {
  if (!programsBuilt({"soccer_server", "player"})) GTEST_SKIP() << "needs soccer_server and player";
  RunningGame game(testDir("silent_leave"));
  startGame(game, 5, 150);
  ::kill(game.server, SIGSTOP);
  expectPlayersLeaveWithin(game, seconds(6), kExitServerLost, kStoppedAnswering);
  ::kill(game.server, SIGCONT);
  expectWholeWeights(game.dir / "weights-Alpha");
  if (!HasFailure()) fs::remove_all(game.dir);
}

TEST(VanishedServer, SilentFor10sThePlayersWaitWhenToldAndPlayOnToTheEnd) {
  if (!programsBuilt({"soccer_server", "player"})) GTEST_SKIP() << "needs soccer_server and player";
  RunningGame game(testDir("silent_wait"));
  startGame(game, 15, 150);
  ::kill(game.server, SIGSTOP);
  std::this_thread::sleep_for(seconds(10));
  for (pid_t p : game.players) EXPECT_FALSE(waitUntil(p, Clock::now()).has_value()) << "a player left during the pause";
  ::kill(game.server, SIGCONT);
  const auto status = waitUntil(game.server, Clock::now() + seconds(90));
  ASSERT_TRUE(status.has_value()) << "the server did not finish the game; see " << game.dir;
  game.server = -1;
  EXPECT_EQ(*status, 0);
  EXPECT_NE(readFile(game.dir / "server.out").find("RESULT Alpha"), std::string::npos) << readFile(game.dir / "server.out");
  expectPlayersLeaveWithin(game, seconds(20), 0, "connected as");
  int shows = 0;
  for (const auto& entry : fs::directory_iterator(game.dir))
    if (entry.path().extension() == ".rcg" && entry.path().filename() != "incomplete.rcg")
      shows = countLinesStartingWith(entry.path(), "(show ");
  EXPECT_GE(shows, 595) << "the game was not played to its end";  // 600 cycles, about one show each
  expectWholeWeights(game.dir / "weights-Alpha");
  if (!HasFailure()) fs::remove_all(game.dir);
}

}  // namespace
}  // namespace pg::faults
