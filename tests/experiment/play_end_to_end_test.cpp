// `experiment play` as a program: with the stand-ins always, with the real server and player when
// they have been built (a short game, server::half_time=10).
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <regex>
#include <string>

#include "experiment/util/files.h"
#include "temp_dir.h"

namespace pg::experiment {
namespace fs = std::filesystem;
namespace {

struct ProgramRun {
  int code = -1;
  std::string output;
};

ProgramRun runProgram(const std::string& command) {
  ProgramRun run;
  FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return run;
  char buffer[4096];
  while (const std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe)) run.output.append(buffer, n);
  const int status = ::pclose(pipe);
  run.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

const std::regex kScoreLine(R"((^|\n)PGLeft \d+ - \d+ PGRight\n)");

TEST(PlayCommand, PrintsTheScoreLineAndWritesAResultRow) {
  const TempDir dir;
  const ProgramRun run = runProgram(std::string(EXPERIMENT_BINARY) + " play --server " + EXPERIMENT_FAKE_SERVER +
                             " --player " + EXPERIMENT_FAKE_PLAYER + " --seed 4 --half-time 10 --game 3 --out " +
                             (dir.path() / "g").string());
  EXPECT_EQ(run.code, 0) << run.output;
  EXPECT_NE(run.output.find("PGLeft 1 - 1 PGRight\n"), std::string::npos) << run.output;  // seed 4: 4%3, 4/3%3
  const std::string row = readTextFile(dir.path() / "g" / "result.csv");
  EXPECT_NE(row.find("\n3,left,PGLeft,PGRight,1,1,6000,"), std::string::npos) << row;
}

TEST(PlayCommand, RealServerAndPlayerShortGame) {
  // The build folder's bin/ by default; PASSGRAD_E2E_BIN_DIR points elsewhere (e.g. another build).
  const char* override_dir = std::getenv("PASSGRAD_E2E_BIN_DIR");
  const fs::path bin = override_dir ? fs::path(override_dir) : fs::path(PASSGRAD_BIN_DIR);
  if (!fs::exists(bin / "soccer_server") || !fs::exists(bin / "player"))
    GTEST_SKIP() << "build/bin/soccer_server or build/bin/player is not built in this build folder";
  const TempDir dir;
  const ProgramRun run = runProgram(std::string(EXPERIMENT_BINARY) + " play --server " + (bin / "soccer_server").string() +
                             " --player " + (bin / "player").string() + " --seed 3 --half-time 10 --timeout 240 --out " +
                             (dir.path() / "g").string());
  EXPECT_EQ(run.code, 0) << run.output;
  EXPECT_TRUE(std::regex_search(run.output, kScoreLine)) << run.output;
}

}  // namespace
}  // namespace pg::experiment
