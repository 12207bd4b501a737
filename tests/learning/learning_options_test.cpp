// Learning settings: defaults of method.md, the shipped conf, and errors that name the line.
#include "learning/learning_options.h"

#include <gtest/gtest.h>

namespace pg::learning {
namespace {

std::string errorOf(const std::string& text) {
  try {
    parseLearningConf(text, "learning.conf");
  } catch (const LearningOptionsError& e) {
    return e.what();
  }
  return "";
}

TEST(LearningOptions, DefaultsAreTheMethodsSettings) {
  const LearningOptions o;
  EXPECT_EQ(o.policy, PolicyMode::Learn);
  EXPECT_EQ(o.temperature, 10.0);
  EXPECT_EQ(o.learning_rate, 0.1);
  EXPECT_EQ(o.greedy_temperature, 0.01);
  EXPECT_EQ(o.reward_baseline, RewardBaseline::None);  // the paper's eq. 6
}

TEST(LearningOptions, ShippedConfHoldsTheSameDefaults) {
  const LearningOptions o = loadLearningConf(PASSGRAD_LEARNING_CONF);
  EXPECT_EQ(o.policy, PolicyMode::Learn);
  EXPECT_EQ(o.temperature, 10.0);
  EXPECT_EQ(o.learning_rate, 0.1);
  EXPECT_EQ(o.greedy_temperature, 0.01);
  EXPECT_EQ(o.weights_dir, "weights");
  EXPECT_EQ(o.episode_log, "");
  EXPECT_EQ(o.save_every_episodes, 50u);
  EXPECT_EQ(o.reward_baseline, RewardBaseline::None);
}

TEST(LearningOptions, RewardBaselineIsNoneOrRunningMean) {
  EXPECT_EQ(parseLearningConf("reward_baseline = running_mean\n", "x").reward_baseline, RewardBaseline::RunningMean);
  EXPECT_EQ(parseLearningConf("reward_baseline = none  # eq. 6\n", "x").reward_baseline, RewardBaseline::None);
  LearningOptions o;
  applyLearningOption(o, "reward_baseline", "running_mean");  // what --reward-baseline calls
  EXPECT_EQ(o.reward_baseline, RewardBaseline::RunningMean);
  applyLearningOption(o, "reward_baseline", "none");
  EXPECT_EQ(o.reward_baseline, RewardBaseline::None);
  EXPECT_EQ(toString(RewardBaseline::RunningMean), "running_mean");
  EXPECT_EQ(parseRewardBaseline("none"), RewardBaseline::None);
  const std::string allowed = "reward_baseline must be none or running_mean";
  EXPECT_NE(errorOf("\nreward_baseline = mean\n").find("learning.conf:2: " + allowed + ", got 'mean'"),
            std::string::npos)
      << errorOf("\nreward_baseline = mean\n");
  for (const char* bad : {"", "None", "running-mean", "running_mean x", "0"})
    EXPECT_NE(errorOf(std::string("reward_baseline = ") + bad + "\n").find(allowed), std::string::npos) << bad;
  o.reward_baseline = RewardBaseline::RunningMean;
  EXPECT_THROW(applyLearningOption(o, "reward_baseline", "yes"), LearningOptionsError);
  EXPECT_EQ(o.reward_baseline, RewardBaseline::RunningMean);  // a rejected value changes nothing
}

TEST(LearningOptions, ParsesNameValueLinesWithComments) {
  const auto o = parseLearningConf(
      "# comment\n\n  policy = greedy   # evaluation\ntemperature=2.5\r\nweights_dir = /tmp/w\n"
      "episode_log = logs/mf{unum}.csv\nsave_every_episodes = 0\nlearning_rate = 0\n",
      "x");
  EXPECT_EQ(o.policy, PolicyMode::Greedy);
  EXPECT_EQ(o.temperature, 2.5);
  EXPECT_EQ(o.weights_dir, "/tmp/w");
  EXPECT_EQ(o.save_every_episodes, 0u);
  EXPECT_EQ(o.learning_rate, 0.0);
  EXPECT_EQ(episodeLogPath(o, 7), "logs/mf7.csv");
}

TEST(LearningOptions, ErrorsNameTheLine) {
  EXPECT_NE(errorOf("policy = learn\nfoo = 1\n").find("learning.conf:2: unknown learning option 'foo'"),
            std::string::npos);
  EXPECT_NE(errorOf("\n\ntemperature\n").find("learning.conf:3: expected 'name = value'"), std::string::npos);
  EXPECT_NE(errorOf("temperature = 0\n").find("learning.conf:1: temperature must be > 0"), std::string::npos);
  EXPECT_NE(errorOf("temperature = -3\n").find(":1:"), std::string::npos);
  EXPECT_NE(errorOf("learning_rate = fast\n").find("not a number"), std::string::npos);
  EXPECT_NE(errorOf("learning_rate = -0.1\n").find("must be >= 0"), std::string::npos);
  EXPECT_NE(errorOf("policy = smart\n").find("learn, greedy or random"), std::string::npos);
  EXPECT_NE(errorOf("= 3\n").find("missing option name"), std::string::npos);
  EXPECT_NE(errorOf("save_every_episodes = -1\n").find("save_every_episodes"), std::string::npos);
  EXPECT_NE(errorOf("weights_dir =\n").find("must not be empty"), std::string::npos);
  EXPECT_THROW(loadLearningConf("/nonexistent/learning.conf"), LearningOptionsError);
}

TEST(LearningOptions, CommandLineStyleOverridesAndLogPaths) {
  LearningOptions o;
  applyLearningOption(o, "policy", "random");
  applyLearningOption(o, "temperature", "0.5");
  EXPECT_EQ(o.policy, PolicyMode::Random);
  EXPECT_EQ(o.temperature, 0.5);
  EXPECT_EQ(toString(PolicyMode::Greedy), "greedy");
  EXPECT_EQ(parsePolicyMode("learn"), PolicyMode::Learn);
  o.weights_dir = "w";
  EXPECT_TRUE(episodeLogPath(o, 8).empty());  // random: no default log
  o.policy = PolicyMode::Greedy;
  EXPECT_TRUE(episodeLogPath(o, 8).empty());
  o.policy = PolicyMode::Learn;
  EXPECT_EQ(episodeLogPath(o, 8), std::filesystem::path("w/midfielder_8_episodes.csv"));
  o.policy = PolicyMode::Random;
  o.episode_log = "r{unum}.csv";
  EXPECT_EQ(episodeLogPath(o, 8), std::filesystem::path("r8.csv"));  // explicit: logged in any mode
  o.episode_log = "none";
  EXPECT_TRUE(episodeLogPath(o, 8).empty());
  o.episode_log = "a/{unum}/{unum}.csv";
  EXPECT_EQ(episodeLogPath(o, 10), std::filesystem::path("a/10/10.csv"));
}

}  // namespace
}  // namespace pg::learning
