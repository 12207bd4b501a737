#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "agent/player_options.h"

namespace pg {
namespace {

TEST(PlayerOptions, DefaultsAndCommandLine) {
  const auto r = parsePlayerOptions(std::vector<std::string>{"--conf", "/dev/null", "--learning-conf", "/none",
                                                             "--host", "10.0.0.2", "--port", "6100", "--team",
                                                             "Foo_1", "--goalie", "--seed", "77", "--log-level",
                                                             "debug", "--log-dir", "/tmp/x", "--reconnect", "4"});
  ASSERT_TRUE(std::holds_alternative<PlayerOptions>(r)) << std::get<OptionsError>(r).message;
  const auto& o = std::get<PlayerOptions>(r);
  EXPECT_EQ(o.host, "10.0.0.2");
  EXPECT_EQ(o.port, 6100);
  EXPECT_EQ(o.team, "Foo_1");
  EXPECT_TRUE(o.goalie);
  ASSERT_TRUE(o.seed.has_value());
  EXPECT_EQ(*o.seed, 77u);
  EXPECT_EQ(o.log_level, "debug");
  EXPECT_EQ(o.log_dir, "/tmp/x");
  EXPECT_EQ(o.reconnect_unum, 4);
  EXPECT_DOUBLE_EQ(o.server_timeout_s, 5.0);
}

TEST(PlayerOptions, NoArgumentsGivesDefaults) {
  const auto r = parsePlayerOptions(std::vector<std::string>{"--conf", "/dev/null", "--learning-conf", "/none"});
  ASSERT_TRUE(std::holds_alternative<PlayerOptions>(r));
  const auto& o = std::get<PlayerOptions>(r);
  EXPECT_FALSE(o.goalie);
  EXPECT_FALSE(o.seed.has_value());
  EXPECT_EQ(o.port, 6000);
  EXPECT_EQ(o.log_level, "off");
  EXPECT_EQ(o.reconnect_unum, 0);
}

TEST(PlayerOptions, UnknownOptionIsAnErrorWithUsage) {
  const auto r = parsePlayerOptions(std::vector<std::string>{"--conf", "/dev/null", "--bogus", "1"});
  ASSERT_TRUE(std::holds_alternative<OptionsError>(r));
  const auto& e = std::get<OptionsError>(r);
  EXPECT_NE(e.message.find("bogus"), std::string::npos) << e.message;
  EXPECT_EQ(e.usage.rfind("usage: player", 0), 0u);
}

TEST(PlayerOptions, BadValuesAreErrors) {
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"--port", "abc"}, {"--port", "70000"}, {"--team", "waytoolongteamname"},
        {"--team", "bad name"}, {"--log-level", "verbose"}, {"--reconnect", "12"}, {"--server-timeout", "0"},
        {"--policy", "sometimes"}, {"--temperature", "-1"}, {"--conf", "/nonexistent/player.conf"}}) {
    std::vector<std::string> full{"--learning-conf", "/none"};
    if (args[0] != "--conf") full.insert(full.end(), {"--conf", "/dev/null"});
    full.insert(full.end(), args.begin(), args.end());
    EXPECT_TRUE(std::holds_alternative<OptionsError>(parsePlayerOptions(full))) << args[0] << " " << args[1];
  }
}

TEST(PlayerOptions, ConfFileFillsWhatTheCommandLineLeavesOpen) {
  const auto path = std::filesystem::temp_directory_path() / "pg_player_options_test.conf";
  {
    std::ofstream out(path);
    out << "# test conf\nteam = FromConf\nport = 6500\nserver-timeout = 2.5\n";
  }
  const auto r = parsePlayerOptions(std::vector<std::string>{"--conf", path.string(), "--learning-conf", "/none",
                                                             "--port", "6600"});
  std::filesystem::remove(path);
  ASSERT_TRUE(std::holds_alternative<PlayerOptions>(r)) << std::get<OptionsError>(r).message;
  const auto& o = std::get<PlayerOptions>(r);
  EXPECT_EQ(o.team, "FromConf");
  EXPECT_EQ(o.port, 6600);  // the command line wins
  EXPECT_DOUBLE_EQ(o.server_timeout_s, 2.5);
}

TEST(PlayerOptions, UnknownKeyInConfFileIsAnError) {
  const auto path = std::filesystem::temp_directory_path() / "pg_player_options_bad.conf";
  { std::ofstream(path) << "colour = red\n"; }
  const auto r = parsePlayerOptions(std::vector<std::string>{"--conf", path.string(), "--learning-conf", "/none"});
  std::filesystem::remove(path);
  ASSERT_TRUE(std::holds_alternative<OptionsError>(r));
  EXPECT_NE(std::get<OptionsError>(r).message.find("colour"), std::string::npos);
}

TEST(PlayerOptions, LearningOptionsOverrideTheLearningConf) {
  const auto path = std::filesystem::temp_directory_path() / "pg_learning_test.conf";
  { std::ofstream(path) << "temperature = 4\nlearning_rate = 0.2\n"; }
  const auto r = parsePlayerOptions(std::vector<std::string>{"--conf", "/dev/null", "--learning-conf",
                                                             path.string(), "--policy", "greedy",
                                                             "--learning-rate", "0.05", "--weights", "/tmp/w",
                                                             "--episode-log", "none", "--decision-log",
                                                             "/tmp/d_{unum}.csv"});
  std::filesystem::remove(path);
  ASSERT_TRUE(std::holds_alternative<PlayerOptions>(r)) << std::get<OptionsError>(r).message;
  const auto& l = std::get<PlayerOptions>(r).learning;
  EXPECT_EQ(l.policy, learning::PolicyMode::Greedy);
  EXPECT_DOUBLE_EQ(l.temperature, 4.0);       // from the learning conf
  EXPECT_DOUBLE_EQ(l.learning_rate, 0.05);    // command line over the conf
  EXPECT_EQ(l.weights_dir, std::filesystem::path("/tmp/w"));
  EXPECT_EQ(l.episode_log, "none");
  EXPECT_EQ(l.decision_log, "/tmp/d_{unum}.csv");
}

TEST(PlayerOptions, TheRewardRuleComesFromTheConfOrTheCommandLine) {
  const auto path = std::filesystem::temp_directory_path() / "pg_reward_test.conf";
  { std::ofstream(path) << "reward = goal\n"; }
  const auto from_conf = parsePlayerOptions(std::vector<std::string>{"--conf", "/dev/null", "--learning-conf", path.string()});
  const auto from_line = parsePlayerOptions(
      std::vector<std::string>{"--conf", "/dev/null", "--learning-conf", path.string(), "--reward", "territory"});
  const auto bad = parsePlayerOptions(std::vector<std::string>{"--conf", "/dev/null", "--reward", "length"});
  const auto plain = parsePlayerOptions(std::vector<std::string>{"--conf", "/dev/null", "--learning-conf", "/nonexistent"});
  std::filesystem::remove(path);
  ASSERT_TRUE(std::holds_alternative<PlayerOptions>(from_conf)) << std::get<OptionsError>(from_conf).message;
  ASSERT_TRUE(std::holds_alternative<PlayerOptions>(from_line)) << std::get<OptionsError>(from_line).message;
  EXPECT_EQ(std::get<PlayerOptions>(from_conf).learning.reward, "goal");
  EXPECT_EQ(std::get<PlayerOptions>(from_line).learning.reward, "territory");
  ASSERT_TRUE(std::holds_alternative<OptionsError>(bad));
  EXPECT_NE(std::get<OptionsError>(bad).message.find("remaining_length"), std::string::npos);
  ASSERT_TRUE(std::holds_alternative<PlayerOptions>(plain)) << std::get<OptionsError>(plain).message;
  EXPECT_EQ(std::get<PlayerOptions>(plain).learning.reward, "inverse_length");
}

TEST(PlayerOptions, ProjectConfFilesAreValid) {
  const std::string root = PASSGRAD_SOURCE_DIR;
  // Its profile (conf/profiles/) is found under the project root, as the player finds it.
  const auto r = parsePlayerOptions(std::vector<std::string>{"--conf", root + "/conf/player.conf"}, root);
  ASSERT_TRUE(std::holds_alternative<PlayerOptions>(r)) << std::get<OptionsError>(r).message;
}

TEST(PlayerOptions, HelpIsNotAnError) {
  const auto r = parsePlayerOptions(std::vector<std::string>{"--help"});
  ASSERT_TRUE(std::holds_alternative<HelpRequested>(r));
  EXPECT_NE(std::get<HelpRequested>(r).text.find("--policy"), std::string::npos);
}

}  // namespace
}  // namespace pg

namespace pg {
namespace {

TEST(PlayerOptions, RelativeConfPathsFallBackToTheProjectRoot) {
  const std::string root = PASSGRAD_SOURCE_DIR;
  // Run from a folder without conf/ (restored at the end).
  struct InTempDir {
    std::filesystem::path old = std::filesystem::current_path();
    InTempDir() { std::filesystem::current_path(std::filesystem::temp_directory_path()); }
    ~InTempDir() { std::filesystem::current_path(old); }
  } in_temp;
  ASSERT_FALSE(std::filesystem::exists("conf/player.conf"));
  const auto r = parsePlayerOptions(std::vector<std::string>{"--conf", "conf/player.conf"}, root);
  ASSERT_TRUE(std::holds_alternative<PlayerOptions>(r)) << std::get<OptionsError>(r).message;
  const auto& o = std::get<PlayerOptions>(r);
  EXPECT_EQ(o.formations, root + "/conf/formations-uva2003.conf");  // the default profile's
  EXPECT_EQ(o.learning_conf, root + "/conf/learning.conf");
  // Without a root, an explicit relative conf that is not there is an error.
  EXPECT_TRUE(std::holds_alternative<OptionsError>(
      parsePlayerOptions(std::vector<std::string>{"--conf", "conf/player.conf"}, "/nonexistent")));
}

}  // namespace
}  // namespace pg
