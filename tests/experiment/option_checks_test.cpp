// The option checks several commands share (src/experiment/cli/option_checks.h): each command that
// makes one refuses the same bad value with the same message, naming its own option, and takes a
// good one.
#include <gtest/gtest.h>

#include "experiment/cli/command_line.h"
#include "parse_for_test.h"

namespace pg::experiment {
namespace {

template <typename T>
const T& parsed(const Command& c) {
  const auto* command = std::get_if<T>(&c);
  if (!command) throw std::runtime_error("not parsed: " + errorOf(c));
  return *command;
}

TEST(OptionChecks, AGreedyTemperatureIsPositiveAndZeroLeavesThePlayersDefault) {
  EXPECT_EQ(errorOf(parse({"evaluate", "--weights", "w", "--out", "e", "--temperature", "-1"})),
            "--temperature must be positive");
  EXPECT_EQ(errorOf(parse({"policies", "--out", "m", "--temperature", "-0.5"})), "--temperature must be positive");
  EXPECT_EQ(errorOf(parse({"table1", "--out", "r", "--eval-temperature", "-1"})), "--eval-temperature must be positive");
  EXPECT_EQ(parsed<EvaluateCommand>(parse({"evaluate", "--weights", "w", "--out", "e", "--temperature", "0.5"})).temperature,
            0.5);
  EXPECT_EQ(parsed<PoliciesCommand>(parse({"policies", "--out", "m", "--temperature", "0.2"})).temperature, 0.2);
  EXPECT_EQ(parsed<Table1Command>(parse({"table1", "--out", "r", "--eval-temperature", "0.1"})).eval_temperature, 0.1);
  EXPECT_FALSE(parsed<EvaluateCommand>(parse({"evaluate", "--weights", "w", "--out", "e", "--temperature", "0"})).temperature);
  EXPECT_FALSE(parsed<PoliciesCommand>(parse({"policies", "--out", "m"})).temperature);
  EXPECT_FALSE(parsed<Table1Command>(parse({"table1", "--out", "r", "--eval-temperature", "0"})).eval_temperature);
}

TEST(OptionChecks, TheRewardBaselineIsNoneOrRunningMean) {
  for (const char* command : {"learn", "table1"}) {
    EXPECT_EQ(errorOf(parse({command, "--out", "r", "--reward-baseline", "median"})),
              "--reward-baseline must be none or running_mean")
        << command;
    for (const char* baseline : {"none", "running_mean"})
      EXPECT_EQ(errorOf(parse({command, "--out", "r", "--reward-baseline", baseline})), "(no error)") << command;
  }
}

TEST(OptionChecks, NoCheckpointAfterTheLastLearningGame) {
  EXPECT_EQ(errorOf(parse({"learn", "--out", "r", "--games", "20", "--checkpoints", "5,30"})),
            "--checkpoints must not exceed --games (20)");
  EXPECT_EQ(errorOf(parse({"table1", "--out", "r", "--games-learn", "20"})),
            "--checkpoints must not exceed --games-learn (20)");
  EXPECT_EQ(parsed<LearnCommand>(parse({"learn", "--out", "r", "--games", "20", "--checkpoints", "5,20"})).checkpoints,
            (std::vector<int>{5, 20}));
  EXPECT_EQ(parsed<Table1Command>(parse({"table1", "--out", "r", "--games-learn", "20", "--checkpoints", "0,20"}))
                .checkpoints,
            (std::vector<int>{0, 20}));
  for (const char* command : {"learn", "table1", "report"})
    EXPECT_EQ(errorOf(parse({command, "--out", "r", "--checkpoints", "5,5"})),
              "--checkpoints needs increasing non-negative numbers like 0,5,10")
        << command;
}

TEST(OptionChecks, SeedsAreDistinctPositiveNumbersForTable1AndReport) {
  for (const char* command : {"table1", "report"}) {
    for (const char* bad : {"1,1", "0", "", "2,x"})
      EXPECT_EQ(errorOf(parse({command, "--out", "r", "--seeds", bad})),
                "--seeds needs distinct positive numbers like 1,2,3")
          << command << " " << bad;
  }
  EXPECT_EQ(parsed<Table1Command>(parse({"table1", "--out", "r", "--seeds", "3,1"})).seeds, (std::vector<int>{3, 1}));
  EXPECT_EQ(parsed<ReportCommand>(parse({"report", "--out", "r", "--seeds", "3,1"})).seeds, (std::vector<int>{3, 1}));
}

TEST(OptionChecks, AnEvaluationPartsGameIsOneOfItsSeries) {
  const std::vector<std::string> table1 = {"table1", "--out", "r", "--games-eval", "4", "--part", "evaluation",
                                           "--eval-n", "5"};
  const std::vector<std::string> policies = {"policies", "--out", "m", "--games", "4", "--part", "evaluation",
                                             "--eval-policy", "u1"};
  for (const char* bad : {"0", "5"}) {
    auto t = table1, p = policies;
    t.insert(t.end(), {"--eval-game", bad});
    p.insert(p.end(), {"--eval-game", bad});
    EXPECT_EQ(errorOf(parse(t)), "--eval-game must lie in 1..--games-eval") << bad;
    EXPECT_EQ(errorOf(parse(p)), "--eval-game must lie in 1..--games") << bad;
  }
  auto t = table1, p = policies;
  t.insert(t.end(), {"--eval-game", "4"});
  p.insert(p.end(), {"--eval-game", "4"});
  EXPECT_EQ(parsed<Table1Command>(parse(t)).part_game, 4);
  EXPECT_EQ(parsed<PoliciesCommand>(parse(p)).part_game, 4);
}

TEST(OptionChecks, AnEmptyProfileOrEraIsRefusedByEveryGameCommand) {
  for (const char* command : {"play", "learn", "table1", "ablation", "policies"}) {
    std::vector<std::string> args = {command, "--out", "r", "--profile", ""};
    EXPECT_EQ(errorOf(parse(args)), "--profile must not be empty") << command;
    args.back() = "passgrad";
    args.insert(args.end(), {"--era", ""});
    EXPECT_EQ(errorOf(parse(args)), "--era must not be empty") << command;
  }
  // ablation's --against is a profile too, and an empty one is named as itself.
  EXPECT_EQ(errorOf(parse({"ablation", "--out", "a", "--against", ""})), "--against must not be empty");
}

TEST(OptionChecks, HelpWinsOverABadOptionExceptForPlay) {
  for (const char* command : {"learn", "evaluate", "table1", "ablation", "policies", "report", "merge"}) {
    const Command c = parse({command, "--bogus", "--help"});
    ASSERT_TRUE(std::holds_alternative<HelpText>(c)) << command << ": " << errorOf(c);
    EXPECT_EQ(std::get<HelpText>(c).text.rfind(std::string("usage: experiment ") + command + " ", 0), 0u) << command;
  }
  // play parses its options first, so a bad one is reported even beside --help.
  EXPECT_EQ(errorOf(parse({"play", "--bogus", "--help"})), "unrecognised option '--bogus'");
}

TEST(SeedList, Parsing) {
  EXPECT_EQ(parseSeedList("1,2,3"), (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(parseSeedList("7,2"), (std::vector<int>{7, 2}));  // any order
  EXPECT_FALSE(parseSeedList(""));
  EXPECT_FALSE(parseSeedList("0"));
  EXPECT_FALSE(parseSeedList("2,1,2"));
  EXPECT_FALSE(parseSeedList("1,,2"));
  EXPECT_FALSE(parseSeedList("-1"));
  EXPECT_FALSE(parseSeedList("1234567"));  // more than six digits
}

}  // namespace
}  // namespace pg::experiment
