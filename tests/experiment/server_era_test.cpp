// --era of every game command: the paper's server (rcssserver 13.2.2's defaults, conf/server/
// rcssserver-13.conf) by default, read and checked as parameters of the server, passed to every game's
// server before --server-arg, and pinned in a run's settings so a resume cannot switch servers.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "experiment/cli/command_line.h"
#include "experiment/series/learning_series.h"
#include "experiment/series/server_era.h"
#include "experiment/util/files.h"
#include "fake_settings.h"
#include "temp_dir.h"
#include "parse_for_test.h"

namespace pg::experiment {
namespace fs = std::filesystem;
namespace {

const fs::path kProjectEras = fs::path(PASSGRAD_SOURCE_DIR) / "conf" / "server";

const GameSettings& settingsOf(const Command& c) {
  if (const auto* play = std::get_if<PlayCommand>(&c)) return play->game;
  if (const auto* learn = std::get_if<LearnCommand>(&c)) return learn->game;
  if (const auto* evaluate = std::get_if<EvaluateCommand>(&c)) return evaluate->game;
  if (const auto* table1 = std::get_if<Table1Command>(&c)) return table1->game;
  if (const auto* policies = std::get_if<PoliciesCommand>(&c)) return policies->game;
  if (const auto* ablation = std::get_if<AblationCommand>(&c)) return ablation->game;
  throw std::runtime_error("not a game command: " +
                           (std::get_if<UsageError>(&c) ? std::get<UsageError>(c).message : std::string("?")));
}

std::string errorOfEra(const std::string& text) {
  const TempDir dir;
  const fs::path file = dir.path() / "era.conf";
  std::ofstream(file) << text;
  try {
    eraArguments(file);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(ServerEra, ThePapersServerIsTheDefaultOfEveryGameCommand) {
  const std::vector<std::vector<std::string>> commands = {
      {"play"}, {"learn", "--out", "/r"}, {"evaluate", "--weights", "none", "--out", "/r"}, {"table1", "--out", "/r"},
      {"policies", "--out", "/r"}, {"ablation", "--out", "/r"}};
  for (const auto& command : commands) {
    EXPECT_EQ(settingsOf(parseCommandLine(command, kInstall)).era, "/opt/pg/conf/server/rcssserver-13.conf")
        << command.front();
    auto other = command;
    other.insert(other.end(), {"--era", "rcssserver-19"});
    EXPECT_EQ(settingsOf(parseCommandLine(other, kInstall)).era, "/opt/pg/conf/server/rcssserver-19.conf")
        << command.front();
  }
  EXPECT_EQ(settingsOf(parseCommandLine({"learn", "--out", "/r", "--era", "/tmp/mine.conf"}, kInstall)).era,
            "/tmp/mine.conf");
  const auto empty = parseCommandLine({"learn", "--out", "/r", "--era", ""}, kInstall);
  ASSERT_TRUE(std::get_if<UsageError>(&empty));
  EXPECT_NE(std::get<UsageError>(empty).message.find("--era"), std::string::npos);
}

TEST(ServerEra, ThePapersEraHoldsRcssserver13sDefaultsWhereTheyDifferFrom19s) {
  const auto era = eraArguments(kProjectEras / "rcssserver-13.conf");
  const auto& args = era.parameters;
  // The values of rcssserver 13.2.2 that issue 21 lists against 19.0.0's, each as one argument.
  for (const char* expected :
       {"server::min_dash_power=-100", "server::dash_angle_step=90", "server::back_dash_rate=0.5",
        "server::side_dash_rate=0.25", "server::stamina_capacity=148600", "server::drop_ball_time=200",
        "player::catchable_area_l_stretch_min=1", "player::catchable_area_l_stretch_max=1",
        "server::foul_detect_probability=0"})
    EXPECT_NE(std::find(args.begin(), args.end(), expected), args.end()) << expected;
  // 13.2.2's catch (no ban after a miss, no punch) is a rule of our server, not a parameter.
  EXPECT_EQ(era.own_server_options, (std::vector<std::string>{"--catch-rules", "13"}));
  EXPECT_EQ(std::count(args.begin(), args.end(), "soccer_server::catch_rules=13"), 0) << "not for a real rcssserver";
  const auto nineteen = eraArguments(kProjectEras / "rcssserver-19.conf");
  EXPECT_TRUE(nineteen.parameters.empty()) << "19's era is the server's defaults";
  EXPECT_TRUE(nineteen.own_server_options.empty());
}

TEST(ServerEra, TheEraGivesItsCatchRuleToOurServerOnly) {
  const TempDir dir;
  GameSettings settings = fakeSettings(dir.path());
  EXPECT_TRUE(ownServerOptionsOf(settings).empty()) << "no era: the server's own rule";
  settings.era = kProjectEras / "rcssserver-13.conf";
  const GameSpec spec = seriesGameSpec(settings, TeamSetup{}, TeamSetup{}, 1, 7, dir.path() / "g");
  EXPECT_EQ(spec.own_server_options, (std::vector<std::string>{"--catch-rules", "13"}));
  EXPECT_EQ(std::count(spec.extra_server_args.begin(), spec.extra_server_args.end(), "--catch-rules"), 0);
}

TEST(ServerEra, ABadEraFileIsRefusedNamingTheFileAndLine) {
  EXPECT_EQ(errorOfEra("# fine\n\nserver::drop_ball_time = 200   # a comment\n"), "(no error)");
  EXPECT_NE(errorOfEra("server::drop_ball_time = 200\nserver::drop_bal_time = 100\n").find(
                "era.conf:2: unknown parameter server::drop_bal_time"),
            std::string::npos);
  EXPECT_NE(errorOfEra("server::min_dash_power = fast\n").find("era.conf:1: parameter 'min_dash_power'"),
            std::string::npos);
  EXPECT_NE(errorOfEra("min_dash_power = -100\n").find("era.conf:1: expected 'server::NAME = VALUE'"),
            std::string::npos);
  EXPECT_NE(errorOfEra("server::min_dash_power\n").find("era.conf:1: expected"), std::string::npos);
  EXPECT_EQ(errorOfEra("soccer_server::catch_rules = 19\n"), "(no error)");
  EXPECT_NE(errorOfEra("soccer_server::catch_rules = 14\n").find("era.conf:1: soccer_server::catch_rules takes 13 or 19"),
            std::string::npos);
  EXPECT_NE(errorOfEra("server::drop_ball_time = 200\nsoccer_server::catch = 13\n").find(
                "era.conf:2: unknown option soccer_server::catch"),
            std::string::npos);
  try {
    eraArguments(kProjectEras / "rcssserver-7.conf");
    ADD_FAILURE() << "a missing era was read";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("rcssserver-13, rcssserver-19"), std::string::npos) << e.what();
  }
}

TEST(ServerEra, TheEraComesBeforeTheServerArguments) {
  const TempDir dir;
  const fs::path era = dir.path() / "old.conf";
  std::ofstream(era) << "server::drop_ball_time = 200\nserver::min_dash_power = -100\n";
  GameSettings settings = fakeSettings(dir.path());
  settings.server_args = {"server::drop_ball_time=50"};
  EXPECT_EQ(serverArgumentsOf(settings), std::vector<std::string>{"server::drop_ball_time=50"});
  settings.era = era;
  const std::vector<std::string> expected = {"server::drop_ball_time=200", "server::min_dash_power=-100",
                                             "server::drop_ball_time=50"};
  EXPECT_EQ(serverArgumentsOf(settings), expected) << "--server-arg must come last, so that it wins";
  const GameSpec spec = seriesGameSpec(settings, TeamSetup{}, TeamSetup{}, 1, 7, dir.path() / "g");
  EXPECT_EQ(spec.extra_server_args, expected);
}

TEST(ServerEra, ALearningRunPinsItsEra) {
  const TempDir dir;
  const fs::path era = dir.path() / "old.conf";
  std::ofstream(era) << "server::drop_ball_time = 200\n";
  PortAllocator ports(defaultFirstPort(), 60000);
  LearningConfig config;
  config.out = dir.path() / "run";
  config.games = 1;
  config.checkpoints = {1};
  config.game = fakeSettings(dir.path());
  config.game.era = era;
  std::ostringstream log;
  ASSERT_EQ(runLearning(config, ports, log).size(), 1u);
  EXPECT_NE(readTextFile(config.out / "learn_settings.txt").find("\nera old fnv1a64:"), std::string::npos);
  // The same file with other values is another era: resuming under it is refused.
  std::ofstream(era) << "server::drop_ball_time = 100\n";
  EXPECT_THROW(runLearning(config, ports, log), std::runtime_error);
  // No era (the server's defaults) writes no line: run folders from before the option resume as they were.
  LearningConfig plain = config;
  plain.out = dir.path() / "plain";
  plain.game.era.clear();
  runLearning(plain, ports, log);
  EXPECT_EQ(readTextFile(plain.out / "learn_settings.txt").find("\nera "), std::string::npos);
}

}  // namespace
}  // namespace pg::experiment
