// --reward of learn, table1 and ablation: parsed and checked against the learning module's rules,
// passed to the learning players, and pinned in the run's settings so a resume cannot switch rules.
#include <gtest/gtest.h>

#include <sstream>

#include "experiment/cli/command_line.h"
#include "experiment/series/learning_series.h"
#include "experiment/util/files.h"
#include "fake_settings.h"
#include "temp_dir.h"
#include "parse_for_test.h"

namespace pg::experiment {
namespace fs = std::filesystem;
namespace {

TEST(RewardOption, LearnTable1AndAblationTakeARegisteredRule) {
  const auto learn = parseCommandLine({"learn", "--out", "/r", "--reward", "goal"}, kInstall);
  ASSERT_TRUE(std::get_if<LearnCommand>(&learn));
  EXPECT_EQ(std::get<LearnCommand>(learn).reward, "goal");
  const auto ablation = parseCommandLine({"ablation", "--out", "/r", "--reward", "remaining_length"}, kInstall);
  ASSERT_TRUE(std::get_if<AblationCommand>(&ablation));
  EXPECT_EQ(std::get<AblationCommand>(ablation).reward, "remaining_length");
  EXPECT_TRUE(std::get<LearnCommand>(parseCommandLine({"learn", "--out", "/r"}, kInstall)).reward.empty());
  for (const char* command : {"learn", "table1", "ablation"}) {
    const auto bad = parseCommandLine({command, "--out", "/r", "--reward", "score"}, kInstall);
    ASSERT_TRUE(std::get_if<UsageError>(&bad)) << command;
    EXPECT_NE(std::get<UsageError>(bad).message.find("inverse_length, remaining_length, territory, goal"),
              std::string::npos)
        << std::get<UsageError>(bad).message;
  }
}

TEST(RewardOption, ALearningRunPinsItsRule) {
  const TempDir dir;
  PortAllocator ports(defaultFirstPort(), 60000);
  LearningConfig config;
  config.out = dir.path() / "run";
  config.games = 1;
  config.checkpoints = {1};
  config.reward = "territory";
  config.game = fakeSettings(dir.path());
  std::ostringstream log;
  ASSERT_EQ(runLearning(config, ports, log).size(), 1u);
  EXPECT_NE(readTextFile(config.out / "learn_settings.txt").find("reward territory\n"), std::string::npos);
  config.reward = "goal";
  EXPECT_THROW(runLearning(config, ports, log), std::runtime_error);
  // The default writes no reward line: a run folder from before the option resumes as it was.
  LearningConfig plain = config;
  plain.out = dir.path() / "plain";
  plain.reward.clear();
  runLearning(plain, ports, log);
  EXPECT_EQ(readTextFile(plain.out / "learn_settings.txt").find("reward"), std::string::npos);
}

}  // namespace
}  // namespace pg::experiment
