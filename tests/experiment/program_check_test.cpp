// A command checks its programs, profile and era once, before its first game, whatever it runs after:
// table1 --seeds runs one table1 per seed, and each used to check them again.
#include <gtest/gtest.h>

#include <sstream>

#include "experiment/cli/command_line.h"
#include "experiment/cli/run_commands.h"
#include "fake_settings.h"
#include "temp_dir.h"

namespace pg::experiment {
namespace fs = std::filesystem;
namespace {

// Two seeds of the smallest table1: one learning game and the evaluations at N = 0 and N = 1.
Table1Command twoSeedTable1(const fs::path& root) {
  Table1Command c;
  c.game = fakeSettings(root);
  c.out = root / "seeds";
  c.games_learn = 1;
  c.games_eval = 1;
  c.jobs = 1;
  c.checkpoints = {0, 1};
  c.seeds = {1, 2};
  return c;
}

// Runs `command` with the real check, counting how often it is made.
struct CountedRun {
  int exit_code = -1;
  int checks = 0;
  std::string log;
};

CountedRun runCounted(const Command& command) {
  CountedRun run;
  std::ostringstream out, log;
  run.exit_code = runCommand(command, out, log, [&](const GameSettings& game) {
    ++run.checks;
    requirePrograms(game);
  });
  run.log = log.str();
  return run;
}

TEST(ProgramCheck, Table1WithSeedsChecksOnceForAllItsSeeds) {
  const TempDir dir;
  const Table1Command c = twoSeedTable1(dir.path());
  const CountedRun whole = runCounted(c);
  ASSERT_EQ(whole.exit_code, 0) << whole.log;
  EXPECT_TRUE(fs::exists(c.out / "seed_2" / "table1.md"));  // both seeds ran
  EXPECT_TRUE(fs::exists(c.out / "seeds.md"));
  EXPECT_EQ(whole.checks, 1);

  // One seed's part checks once too; the combined report plays no game, so it checks nothing.
  Table1Command part = c;
  part.part = Table1Part::Learning;
  part.part_seed = 2;
  const CountedRun learning = runCounted(part);
  EXPECT_EQ(learning.exit_code, 0) << learning.log;
  EXPECT_EQ(learning.checks, 1);
  part.part = Table1Part::Report;
  part.part_seed = 0;
  const CountedRun report = runCounted(part);
  EXPECT_EQ(report.exit_code, 0) << report.log;
  EXPECT_EQ(report.checks, 0);
}

TEST(ProgramCheck, AFailedCheckStopsTable1WithSeedsBeforeAnyGame) {
  const TempDir dir;
  Table1Command c = twoSeedTable1(dir.path());
  c.game.server = dir.path() / "no_server";
  std::ostringstream out, log;
  EXPECT_EQ(runCommand(c, out, log), 1);
  EXPECT_EQ(log.str(), "experiment: server " + c.game.server.string() + " is missing or not executable\n");
  EXPECT_FALSE(fs::exists(c.out / "seed_1"));
}

}  // namespace
}  // namespace pg::experiment
