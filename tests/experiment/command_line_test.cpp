// The experiment command line: defaults, and clear errors with a usage line for bad input.
#include <gtest/gtest.h>

#include <thread>

#include <sstream>

#include "experiment/cli/command_line.h"
#include "experiment/cli/run_commands.h"
#include "parse_for_test.h"

namespace pg::experiment {
namespace {

TEST(CommandLine, PlayDefaults) {
  const auto c = parse({"play", "--seed", "7", "--half-time", "10", "--out", "/tmp/g"});
  const auto* play = std::get_if<PlayCommand>(&c);
  ASSERT_TRUE(play) << errorOf(c);
  EXPECT_EQ(play->game.server, "/opt/pg/build/bin/soccer_server");
  EXPECT_EQ(play->game.player, "/opt/pg/build/bin/player");
  EXPECT_EQ(play->game.working_dir, "/opt/pg");
  EXPECT_EQ(play->seed, 7u);
  ASSERT_TRUE(play->game.half_time);
  EXPECT_DOUBLE_EQ(*play->game.half_time, 10.0);
  EXPECT_EQ(play->left.policy, "random");
  EXPECT_EQ(play->left.episode_log, "none");
  EXPECT_NE(play->left.name, play->right.name);
}

TEST(CommandLine, PlayLearningTeamGetsItsOwnFiles) {
  const auto c = parse({"play", "--left-policy", "learn", "--out", "/tmp/g", "--server", "/x/rcssserver"});
  const auto* play = std::get_if<PlayCommand>(&c);
  ASSERT_TRUE(play) << errorOf(c);
  EXPECT_EQ(play->left.weights, std::filesystem::path("/tmp/g/weights_left"));
  EXPECT_EQ(play->left.episode_log, "/tmp/g/episodes_left/mf_{unum}.csv");
  EXPECT_EQ(play->game.server, "/x/rcssserver");
}

TEST(CommandLine, Table1Defaults) {
  const auto c = parse({"table1", "--out", "/tmp/run"});
  const auto* t = std::get_if<Table1Command>(&c);
  ASSERT_TRUE(t) << errorOf(c);
  EXPECT_EQ(t->games_learn, 50);
  EXPECT_EQ(t->games_eval, 30);
  EXPECT_EQ(t->jobs, std::thread::hardware_concurrency() >= 2 ? 2 : 1);  // evaluations beside the learning
  EXPECT_EQ(t->checkpoints, (std::vector<int>{0, 5, 10, 30, 50}));
  // The paper's base team by default; another profile by name or as a file.
  EXPECT_EQ(t->game.profile, "/opt/pg/conf/profiles/uva2003.conf");
  EXPECT_TRUE(t->reward_baseline.empty());
  const auto other = parse({"table1", "--out", "/tmp/run", "--profile", "passgrad", "--reward-baseline", "running_mean"});
  ASSERT_TRUE(std::get_if<Table1Command>(&other)) << errorOf(other);
  EXPECT_EQ(std::get<Table1Command>(other).game.profile, "/opt/pg/conf/profiles/passgrad.conf");
  EXPECT_EQ(std::get<Table1Command>(other).reward_baseline, "running_mean");
  const auto file = parse({"learn", "--out", "/tmp/run", "--profile", "/tmp/mine.conf"});
  ASSERT_TRUE(std::get_if<LearnCommand>(&file)) << errorOf(file);
  EXPECT_EQ(std::get<LearnCommand>(file).game.profile, "/tmp/mine.conf");
}

TEST(CommandLine, AblationDefaults) {
  const auto c = parse({"ablation", "--out", "/tmp/abl"});
  const auto* a = std::get_if<AblationCommand>(&c);
  ASSERT_TRUE(a) << errorOf(c);
  EXPECT_EQ(a->profile_name, "uva2003");
  EXPECT_EQ(a->jobs, std::thread::hardware_concurrency() >= 2 ? 2 : 1);  // N = 0 beside the learning
  EXPECT_EQ(a->game.profile, "/opt/pg/conf/profiles/uva2003.conf");
  EXPECT_EQ(a->other_name, "passgrad");
  EXPECT_EQ(a->other_profile, "/opt/pg/conf/profiles/passgrad.conf");
  EXPECT_EQ(a->games_learn, 10);
  EXPECT_EQ(a->games_eval, 30);
  EXPECT_EQ(a->checkpoint, 10);
  EXPECT_NE(errorOf(parse({"ablation", "--out", "a", "--checkpoint", "20"})).find("checkpoint"), std::string::npos);
  EXPECT_NE(errorOf(parse({"ablation", "--out", "a", "--against", "uva2003"})).find("another"), std::string::npos);
}

TEST(CommandLine, LearnAndEvaluate) {
  const auto l = parse({"learn", "--games", "3", "--out", "/tmp/r", "--jobs", "4"});
  const auto* learn = std::get_if<LearnCommand>(&l);
  ASSERT_TRUE(learn) << errorOf(l);
  EXPECT_TRUE(learn->jobs_given);
  EXPECT_EQ(learn->checkpoints, (std::vector<int>{3}));
  const auto full = parse({"learn", "--out", "/tmp/r"});
  ASSERT_TRUE(std::get_if<LearnCommand>(&full)) << errorOf(full);
  EXPECT_EQ(std::get<LearnCommand>(full).checkpoints, (std::vector<int>{5, 10, 30, 50}));
  EXPECT_DOUBLE_EQ(learn->temperature, 10.0);
  EXPECT_DOUBLE_EQ(learn->learning_rate, 0.1);
  const auto e = parse({"evaluate", "--weights", "none", "--out", "/tmp/e", "--jobs", "2"});
  const auto* eval = std::get_if<EvaluateCommand>(&e);
  ASSERT_TRUE(eval) << errorOf(e);
  EXPECT_FALSE(eval->weights);
  EXPECT_EQ(eval->jobs, 2);
}

TEST(CommandLine, Errors) {
  EXPECT_EQ(errorOf(parse({})), "no command given");
  EXPECT_NE(errorOf(parse({"fly"})).find("unknown command"), std::string::npos);
  EXPECT_NE(errorOf(parse({"play", "--bogus"})).find("bogus"), std::string::npos);
  EXPECT_NE(errorOf(parse({"play", "--seed", "abc"})).find("seed"), std::string::npos);
  EXPECT_NE(errorOf(parse({"play", "--left-policy", "smart"})).find("left-policy"), std::string::npos);
  EXPECT_NE(errorOf(parse({"play", "--left-policy", "greedy"})).find("weights"), std::string::npos);
  EXPECT_NE(errorOf(parse({"play", "--left", "Same", "--right", "Same"})).find("different"), std::string::npos);
  EXPECT_NE(errorOf(parse({"play", "--left", "far-too-long-team-name"})).find("1-15"), std::string::npos);
  EXPECT_NE(errorOf(parse({"play", "--half-time", "-3"})).find("half-time"), std::string::npos);
  EXPECT_NE(errorOf(parse({"learn", "--games", "5"})).find("out"), std::string::npos);
  EXPECT_NE(errorOf(parse({"learn", "--out", "r", "--games", "0"})).find("games"), std::string::npos);
  EXPECT_NE(errorOf(parse({"learn", "--out", "r", "--games", "20", "--checkpoints", "5,30"})).find("exceed"),
            std::string::npos);
  EXPECT_NE(errorOf(parse({"evaluate", "--out", "e"})).find("weights"), std::string::npos);
  EXPECT_NE(errorOf(parse({"evaluate", "--weights", "w", "--out", "e", "--jobs", "0"})).find("jobs"),
            std::string::npos);
  EXPECT_NE(errorOf(parse({"table1", "--out", "r", "--checkpoints", "0,10,5"})).find("checkpoints"),
            std::string::npos);
  EXPECT_NE(errorOf(parse({"table1", "--out", "r", "--games-learn", "20"})).find("exceed"), std::string::npos);
  EXPECT_NE(errorOf(parse({"merge", "--out", "m.csv"})).find("input"), std::string::npos);
  EXPECT_NE(errorOf(parse({"learn", "--out", "r", "--reward-baseline", "median"})).find("reward-baseline"),
            std::string::npos);
  EXPECT_NE(errorOf(parse({"table1", "--out", "r", "--profile", ""})).find("profile"), std::string::npos);
}

TEST(CommandLine, UnknownProfileIsAClearErrorNamingTheKnownOnes) {
  const InstallPaths project{PASSGRAD_SOURCE_DIR "/build/bin", PASSGRAD_SOURCE_DIR};
  std::ostringstream out, log;
  const Command c = parseCommandLine({"play", "--out", "/tmp/never-used", "--profile", "uva2004", "--server", "/bin/true",
                                      "--player", "/bin/true"},
                                     project);
  EXPECT_EQ(runCommand(c, out, log), 1);
  EXPECT_NE(log.str().find("uva2004.conf"), std::string::npos) << log.str();
  EXPECT_NE(log.str().find("passgrad, uva2003"), std::string::npos) << log.str();
}

TEST(CommandLine, UsageErrorExitsWithTwoAndAUsageLine) {
  std::ostringstream out, log;
  EXPECT_EQ(runCommand(parse({"play", "--bogus"}), out, log), 2);
  EXPECT_NE(log.str().find("usage: experiment play"), std::string::npos) << log.str();
}

TEST(CommandLine, MissingServerIsAClearError) {
  std::ostringstream out, log;
  EXPECT_EQ(runCommand(parse({"play", "--out", "/tmp/never-used", "--server", "/nonexistent/soccer_server"}), out, log),
            1);
  EXPECT_NE(log.str().find("/nonexistent/soccer_server"), std::string::npos) << log.str();
}

TEST(CheckpointList, Parsing) {
  EXPECT_EQ(parseCheckpointList("0,5,10,30,50"), (std::vector<int>{0, 5, 10, 30, 50}));
  EXPECT_EQ(parseCheckpointList("3"), (std::vector<int>{3}));
  EXPECT_FALSE(parseCheckpointList(""));
  EXPECT_FALSE(parseCheckpointList("5,5"));
  EXPECT_FALSE(parseCheckpointList("5,,10"));
  EXPECT_FALSE(parseCheckpointList("-1,5"));
  EXPECT_FALSE(parseCheckpointList("1,x"));
}

}  // namespace
}  // namespace pg::experiment
