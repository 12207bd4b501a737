// experiment policies: the policy set and its options, the paired sign test, and a whole (tiny) map on
// the stand-in server and player: every policy meets the same seeds, resumes, and refuses a policy
// changed under its name.
#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <sstream>

#include "experiment/cli/command_line.h"
#include "experiment/policies/policy_map.h"
#include "experiment/policies/policy_map_report.h"
#include "experiment/results/results_file.h"
#include "experiment/util/files.h"
#include "fake_settings.h"
#include "learning/weights_store.h"
#include "temp_dir.h"
#include "parse_for_test.h"

namespace pg::experiment {
namespace fs = std::filesystem;
namespace {

std::vector<std::string> namesOf(const std::vector<PolicySpec>& set) {
  std::vector<std::string> names;
  for (const auto& p : set) names.push_back(p.name);
  return names;
}

TEST(PolicySet, TheDefaultSetIsTheUnitVectorsTheirNegativesOnesAndRandom) {
  const auto c = parseCommandLine({"policies", "--out", "/tmp/map"}, kInstall);
  const auto* p = std::get_if<PoliciesCommand>(&c);
  ASSERT_TRUE(p) << errorOf(c);
  const std::vector<std::string> expected{"random", "u1",     "u2",     "u3",     "u4",     "u5",  "neg_u1",
                                          "neg_u2", "neg_u3", "neg_u4", "neg_u5", "ones"};
  EXPECT_EQ(namesOf(p->policies), expected);
  EXPECT_TRUE(p->policies[0].isRandom());
  EXPECT_EQ(*p->policies[4].weights, (PolicyWeights{0, 0, 0, 1, 0}));
  EXPECT_EQ(*p->policies[7].weights, (PolicyWeights{0, -1, 0, 0, 0}));
  EXPECT_EQ(*p->policies[11].weights, (PolicyWeights{1, 1, 1, 1, 1}));
  EXPECT_EQ(p->games, 30);
  EXPECT_EQ(p->seed, 1u);
  EXPECT_FALSE(p->temperature);
  EXPECT_EQ(p->game.profile, fs::path("/opt/pg/conf/profiles/uva2003.conf"));
}

TEST(PolicySet, GivenPoliciesReplaceTheDefaultsAndFromAddsCheckpoints) {
  const auto c = parseCommandLine({"policies", "--out", "/tmp/map", "--policy", "attack=0,0,0,1,0", "--policy",
                                   "safe=1,1,1,0,0", "--from", "/runs/default/checkpoints/50", "--from",
                                   "late=/runs/b/checkpoints/30", "--games", "16", "--jobs", "1", "--profile",
                                   "passgrad", "--temperature", "0.05"},
                                  kInstall);
  const auto* p = std::get_if<PoliciesCommand>(&c);
  ASSERT_TRUE(p) << errorOf(c);
  EXPECT_EQ(namesOf(p->policies), (std::vector<std::string>{"random", "attack", "safe", "default-N50", "late"}));
  EXPECT_EQ(*p->policies[2].weights, (PolicyWeights{1, 1, 1, 0, 0}));
  EXPECT_EQ(p->policies[3].from, fs::path("/runs/default/checkpoints/50"));
  EXPECT_FALSE(p->policies[3].weights);
  EXPECT_EQ(p->policies[4].from, fs::path("/runs/b/checkpoints/30"));
  EXPECT_EQ(p->games, 16);
  EXPECT_EQ(p->jobs, 1);
  ASSERT_TRUE(p->temperature);
  EXPECT_DOUBLE_EQ(*p->temperature, 0.05);
  EXPECT_EQ(p->game.profile, fs::path("/opt/pg/conf/profiles/passgrad.conf"));
}

TEST(PolicySet, BadPoliciesAreClearErrors) {
  const auto error = [](std::vector<std::string> extra) {
    std::vector<std::string> args{"policies", "--out", "/tmp/map"};
    args.insert(args.end(), extra.begin(), extra.end());
    return errorOf(parseCommandLine(args, kInstall));
  };
  EXPECT_NE(error({"--policy", "a=1,2,3,4"}).find("five weights"), std::string::npos);
  EXPECT_NE(error({"--policy", "a=1,2,x,4,5"}).find("weight 3"), std::string::npos);
  EXPECT_NE(error({"--policy", "1,2,3,4,5"}).find("NAME="), std::string::npos);
  EXPECT_NE(error({"--policy", "a/b=1,2,3,4,5"}).find("name"), std::string::npos);
  EXPECT_NE(error({"--policy", "a=1,2,3,4,5", "--policy", "a=0,0,0,0,1"}).find("two policies"), std::string::npos);
  EXPECT_NE(error({"--policy", "random=1,0,0,0,0"}).find("random-pass row"), std::string::npos);
  EXPECT_NE(error({"--games", "0"}).find("--games"), std::string::npos);
  EXPECT_NE(error({"--temperature", "-1"}).find("--temperature"), std::string::npos);
  // w = 0 under the random row's name is the random row itself, not a second one.
  const auto c = parseCommandLine({"policies", "--out", "/m", "--policy", "random=0,0,0,0,0"}, kInstall);
  ASSERT_TRUE(std::get_if<PoliciesCommand>(&c)) << errorOf(c);
  EXPECT_EQ(namesOf(std::get<PoliciesCommand>(c).policies), (std::vector<std::string>{"random"}));
}

GameRecord game(int number, int goals_for, int goals_against, std::uint64_t seed) {
  GameRecord r;
  r.game = number;
  r.subject_side = number % 2 ? Side::Left : Side::Right;
  r.left_team = number % 2 ? "PGEval" : "PGRandom";
  r.right_team = number % 2 ? "PGRandom" : "PGEval";
  r.left_score = number % 2 ? goals_for : goals_against;
  r.right_score = number % 2 ? goals_against : goals_for;
  r.seed = seed;
  return r;
}

TEST(PairedSignTest, ComparesTheGoalDifferenceGameByGameOnTheSameSeed) {
  const std::vector<GameRecord> random{game(1, 1, 1, 11), game(2, 0, 2, 12), game(3, 2, 0, 13), game(4, 1, 0, 14),
                                       game(5, 3, 3, 15)};
  // Better in 1, 2 and 5, worse in 3, tied in 4; game 6 has no random partner, game 5's seed differs.
  const std::vector<GameRecord> policy{game(1, 2, 1, 11), game(2, 1, 2, 12), game(3, 0, 0, 13), game(4, 2, 1, 14),
                                       game(5, 4, 3, 99), game(6, 9, 0, 16)};
  const PairedComparison c = pairedSignTest(policy, random);
  EXPECT_EQ(c.pairs, 4);
  EXPECT_EQ(c.better, 2);
  EXPECT_EQ(c.worse, 1);
  EXPECT_EQ(c.ties, 1);
  ASSERT_TRUE(c.p_value);
  EXPECT_DOUBLE_EQ(*c.p_value, 1.0);  // 2 of 3 under p = 1/2: every outcome is as likely or less
  // Ten better out of ten: p = 2 / 2^10.
  std::vector<GameRecord> base, strong;
  for (int k = 1; k <= 10; ++k) {
    base.push_back(game(k, 0, 1, 100 + k));
    strong.push_back(game(k, 2, 1, 100 + k));
  }
  const auto all = pairedSignTest(strong, base);
  EXPECT_EQ(all.better, 10);
  EXPECT_NEAR(*all.p_value, 2.0 / 1024.0, 1e-12);
  EXPECT_FALSE(pairedSignTest(base, base).p_value);  // all tied: no test
}

TEST(PolicyMap, EveryPolicyPlaysTheSameSeedsResumesAndPinsItsWeights) {
  const TempDir dir;
  PortAllocator ports(defaultFirstPort(), 60000);
  const fs::path checkpoint = dir.path() / "run" / "checkpoints" / "5";
  fs::create_directories(checkpoint);
  std::ofstream(checkpoint / "midfielder_8.weights") << "3\n";
  PolicyMapConfig config;
  config.out = dir.path() / "map";
  config.policies = policySet({parsePolicyOption("attack=0,0,0,1,0")}, {parseFromOption(checkpoint.string())});
  config.games = 3;
  config.jobs = 2;
  config.seed = 7;
  config.game = fakeSettings(dir.path());
  std::ostringstream log;
  const auto written = runPolicyMap(config, ports, log);
  ASSERT_EQ(written.size(), 2u);

  // The same seeds and sides for every policy, game by game: the comparison is paired.
  std::map<int, std::set<std::uint64_t>> seeds_of_game;
  for (const auto& name : {"random", "attack", "run-N5"}) {
    const auto records = loadResults(evaluationResults(policyFolder(config.out, name)), evaluationCsvHeader()).records;
    ASSERT_EQ(records.size(), 3u) << name;
    for (const GameRecord& r : records) {
      seeds_of_game[r.game].insert(r.seed);
      EXPECT_EQ(r.subject_side, r.game % 2 ? Side::Left : Side::Right);
      EXPECT_EQ(r.subject_side == Side::Left ? r.left_team : r.right_team, "PGEval");
    }
  }
  for (const auto& [number, seeds] : seeds_of_game) {
    ASSERT_EQ(seeds.size(), 1u) << number;
    EXPECT_EQ(*seeds.begin(), evaluationSeed(7, number));
  }
  // A fixed w is written for every field player, in the player's weights format.
  const auto record = learning::loadWeights(learning::weightsPath(policyFolder(config.out, "attack") / "source_weights", 8), 8);
  ASSERT_TRUE(record);
  EXPECT_EQ(record->weights, (learning::Weights{0, 0, 0, 1, 0}));
  EXPECT_TRUE(fs::exists(policyFolder(config.out, "attack") / "source_weights" / "midfielder_2.weights"));
  EXPECT_TRUE(fs::exists(policyFolder(config.out, "attack") / "source_weights" / "midfielder_11.weights"));
  // The random row is the random-pass team itself: no weights.
  EXPECT_FALSE(fs::exists(policyFolder(config.out, "random") / "weights"));

  // The table: one row per policy, the random row first; the stand-in server's score follows from the
  // seed alone, so every pair is tied.
  const std::string csv = readTextFile(config.out / "policies.csv");
  std::istringstream lines(csv);
  std::vector<std::string> rows;
  for (std::string line; std::getline(lines, line);) rows.push_back(line);
  ASSERT_EQ(rows.size(), 4u) << csv;
  EXPECT_EQ(rows[0].rfind("policy,source,w1,", 0), 0u);
  EXPECT_EQ(rows[1].rfind("random,fixed,0.00,0.00,0.00,0.00,0.00,3,", 0), 0u) << rows[1];
  EXPECT_EQ(rows[2].rfind("attack,fixed,0.00,0.00,0.00,1.00,0.00,3,", 0), 0u) << rows[2];
  EXPECT_NE(rows[2].find(",3,0,0,3,,"), std::string::npos) << rows[2];  // 3 pairs, all tied, no p
  EXPECT_EQ(rows[3].rfind("run-N5," + checkpoint.string() + ",,,,,,3,", 0), 0u) << rows[3];
  // What the evaluated midfielders chose (the stand-in: 6 dribbles, 7 passes back to the goalkeeper,
  // 8 and 9 forward): 4 decisions a game.
  EXPECT_NE(rows[2].find(",12,0.250,9,0.667,0.333,0.333,"), std::string::npos) << rows[2];
  const std::string md = readTextFile(config.out / "policies.md");
  EXPECT_NE(md.find("| attack | 0.00, 0.00, 0.00, 1.00, 0.00 | 3 |"), std::string::npos) << md;
  EXPECT_NE(md.find("(baseline)"), std::string::npos) << md;

  // Resumed with nothing missing, no game is played; one more game per policy plays just that one.
  std::ostringstream again;
  runPolicyMap(config, ports, again);
  EXPECT_EQ(again.str().find("] game "), std::string::npos) << again.str();
  EXPECT_EQ(again.str().find("game 1 of"), std::string::npos) << again.str();
  // Other weights under a name already played: refused, nothing mixed.
  PolicyMapConfig changed = config;
  changed.policies = policySet({parsePolicyOption("attack=0,0,0,2,0")}, {});
  std::ostringstream refused;
  EXPECT_THROW(runPolicyMap(changed, ports, refused), std::runtime_error);
}

}  // namespace
}  // namespace pg::experiment
