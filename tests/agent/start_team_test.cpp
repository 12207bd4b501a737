// scripts/start_team.sh with a stand-in player program: start order, goalie flag, options passed on,
// one log file per player in the folder it prints, and Ctrl-C stopping every player.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <signal.h>
#include <sstream>
#include <string>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;

std::string run(const std::string& command) {
  std::string out;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) return out;
  char buf[512];
  while (std::fgets(buf, sizeof buf, pipe)) out += buf;
  ::pclose(pipe);
  return out;
}

std::string readFile(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

struct StartTeamTest : ::testing::Test {
  fs::path dir = fs::temp_directory_path() / ("pg_start_team_" + std::to_string(::getpid()));
  fs::path fake = dir / "fake_player.sh";
  std::string script = std::string(PASSGRAD_SOURCE_DIR) + "/scripts/start_team.sh";

  void writeFake(const std::string& body) {
    fs::create_directories(dir);
    std::ofstream(fake) << "#!/usr/bin/env bash\n" << body << "\n";
    fs::permissions(fake, fs::perms::owner_all);
  }
  std::string env() const {
    return "PLAYER_BIN=" + fake.string() + " LOG_ROOT=" + (dir / "logs").string() + " START_GAP=0.01 ";
  }
  void TearDown() override { fs::remove_all(dir); }
};

TEST_F(StartTeamTest, StartsGoalieFirstThenTenPlayersWithOneLogEach) {
  writeFake("echo \"$(date +%s%N) $*\"; echo 'player: connected as l 1' >&2; sleep 0.05");
  const std::string out = run(env() + script + " -h 10.1.2.3 -p 6123 -t Tigers --policy greedy --seed 4 2>&1");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(out, m, std::regex("player logs in (\\S+)"))) << out;
  const fs::path logs = m[1].str();
  long previous = 0;
  for (int unum = 1; unum <= 11; ++unum) {
    char name[32];
    std::snprintf(name, sizeof name, "player-%02d.log", unum);
    const std::string line = readFile(logs / name);
    ASSERT_FALSE(line.empty()) << name;
    EXPECT_NE(line.find("--host 10.1.2.3 --port 6123 --team Tigers"), std::string::npos) << line;
    EXPECT_NE(line.find("--policy greedy --seed 4"), std::string::npos) << line;
    EXPECT_EQ(line.find("--goalie") != std::string::npos, unum == 1) << line;
    const long started = std::stol(line.substr(0, line.find(' ')));
    EXPECT_GT(started, previous) << "player " << unum << " started before player " << unum - 1;
    previous = started;
  }
  EXPECT_NE(out.find("team Tigers finished"), std::string::npos) << out;
}

TEST_F(StartTeamTest, StopSignalStopsEveryPlayer) {
  writeFake("echo $$ > \"$(dirname \"$0\")/pid.$RANDOM$RANDOM\"; echo 'player: connected as l 1' >&2; exec sleep 30");
  const auto start = std::chrono::steady_clock::now();
  // Start the team in the background, stop it once all eleven are up, and wait for it. (A background
  // job of a non-interactive shell ignores SIGINT, so the test sends TERM, which the script traps
  // the same way as the Ctrl-C of a terminal.)
  const std::string out = run("(" + env() + "" + script + " -t Cats >/dev/null 2>&1 & pid=$!; "
                              "for i in $(seq 100); do [ $(ls " + dir.string() + "/pid.* 2>/dev/null | wc -l) -ge 11 ] && break; sleep 0.05; done; "
                              "kill -TERM $pid; wait $pid; echo status=$?)");
  const auto took = std::chrono::steady_clock::now() - start;
  EXPECT_LT(took, std::chrono::seconds(20));
  EXPECT_NE(out.find("status="), std::string::npos);
  int alive = 0, players = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().filename().string().rfind("pid.", 0) != 0) continue;
    ++players;
    const int pid = std::stoi(readFile(entry.path()));
    alive += ::kill(pid, 0) == 0 ? 1 : 0;
  }
  EXPECT_EQ(players, 11);
  EXPECT_EQ(alive, 0);
}

TEST_F(StartTeamTest, MissingPlayerProgramIsAClearError) {
  const std::string out = run("PLAYER_BIN=/nonexistent/player " + script + " -t X 2>&1; echo status=$?");
  EXPECT_NE(out.find("no player program"), std::string::npos) << out;
  EXPECT_NE(out.find("status=1"), std::string::npos) << out;
}

}  // namespace
