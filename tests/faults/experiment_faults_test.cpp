// `experiment` when things go wrong (scaled-down versions of bench/faults/kill_experiment.sh and of the
// vanished-server runs): short learning series (100-cycle games) on our server.
// - the server of a game is killed (SIGKILL) or goes silent for 10 s mid-game: the game is marked
//   failed, played again, and the series ends with the same weights, episode logs and scores as a
//   series where nothing happened (seeded games repeat exactly);
// - the experiment itself is killed (SIGKILL) at seeded random moments and started again each time:
//   the finished run is byte-identical to an uninterrupted one.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/stat.h>

#include <algorithm>
#include <fstream>
#include <random>
#include <sstream>
#include <thread>

#include "fault_support.h"

namespace pg::faults {
namespace {

namespace fs = std::filesystem;
using std::chrono::milliseconds;
using std::chrono::seconds;

constexpr int kGames = 2;

std::vector<std::string> learnArgs(const fs::path& out, int games, const fs::path& server) {
  return {(binDir() / "experiment").string(), "learn", "--games", std::to_string(games), "--checkpoints", "1",
          "--half-time", "5", "--seed", "3", "--out", out.string(), "--server", server.string(),
          "--root", sourceDir().string()};
}

int runToEnd(const std::vector<std::string>& args, const fs::path& output) {
  const pid_t pid = spawn(args, output);
  const auto status = waitUntil(pid, Clock::now() + seconds(240));
  if (!status) killAndReap(pid);
  return status.value_or(-1);
}

// learn.csv without the wall-clock column (the 8th of 9).
std::string rowsWithoutWallTime(const fs::path& csv) {
  std::istringstream in(readFile(csv));
  std::string out;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> fields;
    std::istringstream s(line);
    for (std::string f; std::getline(s, f, ',');) fields.push_back(f);
    for (std::size_t i = 0; i < fields.size(); ++i)
      if (i != 7) out += fields[i] + (i + 1 < fields.size() ? "," : "\n");
  }
  return out;
}

// Every file under `sub` of both runs, byte for byte, with the same file list.
void expectSameFiles(const fs::path& a, const fs::path& b, const std::string& sub) {
  std::vector<std::string> files_a, files_b;
  for (const auto& e : fs::recursive_directory_iterator(a / sub))
    if (e.is_regular_file()) files_a.push_back(fs::relative(e.path(), a).string());
  for (const auto& e : fs::recursive_directory_iterator(b / sub))
    if (e.is_regular_file()) files_b.push_back(fs::relative(e.path(), b).string());
  std::sort(files_a.begin(), files_a.end());
  std::sort(files_b.begin(), files_b.end());
  ASSERT_EQ(files_a, files_b) << sub;
  ASSERT_FALSE(files_a.empty()) << sub;
  for (const auto& f : files_a) EXPECT_TRUE(readFile(a / f) == readFile(b / f)) << f << " differs";
}

void expectSameRun(const fs::path& reference, const fs::path& run) {
  EXPECT_EQ(rowsWithoutWallTime(reference / "learn.csv"), rowsWithoutWallTime(run / "learn.csv"));
  expectSameFiles(reference, run, "weights");
  expectSameFiles(reference, run, "episodes");
  expectSameFiles(reference, run, "checkpoints");
}

// A stand-in "soccer_server" that runs the real one and, the first time only, does `fault` to it once
// the game has played 40 cycles (show records in the running game log of its game_log_dir).
fs::path faultyServer(const fs::path& dir, const std::string& fault) {
  fs::create_directories(dir / "wrap");
  const fs::path script = dir / "wrap" / "soccer_server";
  std::ofstream(script) << "#!/bin/sh\n"
                           "real='" << (binDir() / "soccer_server").string() << "'\n"
                           "mark='" << (dir / "wrap" / "done").string() << "'\n"
                           "[ -e \"$mark\" ] && exec \"$real\" \"$@\"\n"
                           "touch \"$mark\"\n"
                           "logs=.\n"
                           "for a in \"$@\"; do case \"$a\" in server::game_log_dir=*) logs=${a#*=} ;; esac; done\n"
                           "\"$real\" \"$@\" &\n"
                           "pid=$!\n"
                           "i=0\n"
                           "while [ $i -lt 600 ]; do\n"
                           "  n=$(grep -c '^(show ' \"$logs/incomplete.rcg\" 2>/dev/null)\n"
                           "  [ \"${n:-0}\" -ge 40 ] && break\n"
                           "  sleep 0.05; i=$((i + 1))\n"
                           "done\n"
                        << fault << "\n"
                           "wait $pid\n";
  fs::permissions(script, fs::perms::owner_all);
  return script;
}

class ExperimentFaults : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!programsBuilt({"soccer_server", "player", "experiment"})) GTEST_SKIP() << "needs soccer_server, player, experiment";
    dir_ = testDir(::testing::UnitTest::GetInstance()->current_test_info()->name());
    reference_ = dir_ / "reference";
    ASSERT_EQ(runToEnd(learnArgs(reference_, kGames, binDir() / "soccer_server"), dir_ / "reference.out"), 0)
        << readFile(dir_ / "reference.out");
  }
  void TearDown() override {
    if (!HasFailure() && !dir_.empty()) fs::remove_all(dir_);
  }
  fs::path dir_, reference_;
};

TEST_F(ExperimentFaults, AGameWhoseServerWasKilledIsPlayedAgainAndTheSeriesIsUnchanged) {
  const fs::path run = dir_ / "run";
  const fs::path server = faultyServer(dir_, "kill -KILL $pid");
  ASSERT_EQ(runToEnd(learnArgs(run, kGames, server), dir_ / "run.out"), 0) << readFile(dir_ / "run.out");
  const std::string output = readFile(dir_ / "run.out");
  EXPECT_NE(output.find("learn: game 1 failed"), std::string::npos) << output;
  EXPECT_EQ(output.find("at start-up"), std::string::npos) << "killed too early: " << output;
  EXPECT_NE(output.find("playing it again"), std::string::npos) << output;
  expectSameRun(reference_, run);
}

TEST_F(ExperimentFaults, AGameWhoseServerWentSilentFor10sIsPlayedAgainAndTheSeriesIsUnchanged) {
  const fs::path run = dir_ / "run";
  const fs::path server = faultyServer(dir_, "kill -STOP $pid; sleep 10; kill -CONT $pid");
  ASSERT_EQ(runToEnd(learnArgs(run, kGames, server), dir_ / "run.out"), 0) << readFile(dir_ / "run.out");
  const std::string output = readFile(dir_ / "run.out");
  EXPECT_NE(output.find("learn: game 1 failed"), std::string::npos) << output;
  expectSameRun(reference_, run);
}

TEST_F(ExperimentFaults, AnExperimentKilledAtRandomMomentsEndsAsAnUninterruptedOne) {
  const fs::path run = dir_ / "run";
  std::mt19937 rng(12);
  std::uniform_int_distribution<int> moment_ms(300, 4000);
  for (int kill = 0; kill < 4; ++kill) {
    const pid_t pid = spawn(learnArgs(run, kGames, binDir() / "soccer_server"), dir_ / ("attempt" + std::to_string(kill)));
    std::this_thread::sleep_for(milliseconds(moment_ms(rng)));
    killAndReap(pid);
    std::this_thread::sleep_for(milliseconds(300));  // its server and players die with it
  }
  ASSERT_EQ(runToEnd(learnArgs(run, kGames, binDir() / "soccer_server"), dir_ / "run.out"), 0) << readFile(dir_ / "run.out");
  expectSameRun(reference_, run);
}

}  // namespace
}  // namespace pg::faults
