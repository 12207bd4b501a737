// `experiment submit policies ... --slurm` against the stand-in sbatch and squeue: one job array, a
// game per task (policy x game), and a report job after it; the jobs, run here, must leave the map a
// local `experiment policies` leaves; a task that never ran is named by the report job, and the same
// submit again plays only it. And the parts' options: `policies --part evaluation|report`.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "experiment/cli/command_line.h"
#include "experiment/util/files.h"
#include "fake_settings.h"
#include "stand_in_slurm.h"
#include "parse_for_test.h"

namespace pg::experiment {
namespace fs = std::filesystem;
namespace {
using namespace testing;

// Two policies (random, always first, and u4) with 2 games each on the stand-in programs.
std::string mapOptions(const fs::path& out) {
  return fakeGameOptions() + " --policy u4=0,0,0,1,0 --games 2 --seed 3 --out " + out.string();
}

void expectSameMap(const fs::path& local, const fs::path& cluster) {
  for (const std::string policy : {"random", "u4"}) {
    const fs::path dir = fs::path("policies") / policy;
    EXPECT_NE(readTextFile(cluster / dir / "eval.csv").find("\n2,"), std::string::npos) << policy;
    EXPECT_EQ(rowsWithoutWallTime(local / dir / "eval.csv"), rowsWithoutWallTime(cluster / dir / "eval.csv")) << policy;
    EXPECT_EQ(withoutPath(readTextFile(local / dir / "eval_settings.txt"), local.string()),
              withoutPath(readTextFile(cluster / dir / "eval_settings.txt"), cluster.string()))
        << policy;
    EXPECT_EQ(readTextFile(local / dir / "policy.txt"), readTextFile(cluster / dir / "policy.txt")) << policy;
    for (const int game : {1, 2})
      EXPECT_TRUE(fs::is_directory(cluster / dir / "games" / ("eval_00" + std::to_string(game)))) << policy << game;
    EXPECT_FALSE(fs::exists(cluster / dir / "tasks")) << policy;
  }
  EXPECT_EQ(readTextFile(local / "policies" / "u4" / "weights" / "midfielder_8.weights"),
            readTextFile(cluster / "policies" / "u4" / "weights" / "midfielder_8.weights"));
  EXPECT_FALSE(readTextFile(cluster / "policies.csv").empty());
  EXPECT_EQ(readTextFile(local / "policies.csv"), readTextFile(cluster / "policies.csv"));
  EXPECT_EQ(withoutPath(readTextFile(local / "policies.md"), local.string()),
            withoutPath(readTextFile(cluster / "policies.md"), cluster.string()));
}

TEST(SlurmPolicies, AMapIsOneArrayOfGamesAndAReportAfterIt) {
  const StandInSlurm slurm;
  const fs::path out = slurm.root() / "map";
  const ProgramRun submitted = slurm.experiment("submit policies" + mapOptions(out) + " --slurm --sbatch-arg=--qos=low");
  ASSERT_EQ(submitted.code, 0) << submitted.output;
  const auto calls = slurm.calls();
  ASSERT_EQ(calls.size(), 2u) << submitted.output;
  EXPECT_EQ(calls[0].key(), "games");
  EXPECT_EQ(calls[1].key(), "report");
  for (const auto& call : calls) {
    EXPECT_TRUE(call.has("--qos=low"));
    EXPECT_NE(call.script.find("\ncd " + slurm.root().string() + "\n"), std::string::npos) << call.script;
  }
  const std::string own = std::string("exec ") + EXPERIMENT_BINARY + " policies" + mapOptions(out);
  // Tasks 1, 2: random's games; 3, 4: u4's.
  EXPECT_EQ(arrayTasks(calls[0].script), (std::vector<int>{1, 2, 3, 4}));
  EXPECT_EQ(calls[0].valueOf("--dependency="), "");
  EXPECT_NE(calls[0].script.find(own + " --part evaluation --eval-task \"$SLURM_ARRAY_TASK_ID\"\n"), std::string::npos)
      << calls[0].script;
  EXPECT_NE(calls[0].script.find("#SBATCH --output=" + (out / "slurm" / "logs" / "games-%A_%a.out").string() + "\n"),
            std::string::npos)
      << calls[0].script;
  EXPECT_EQ(calls[1].valueOf("--dependency="), "afterany:" + calls[0].id);
  EXPECT_NE(calls[1].script.find(own + " --part report\n"), std::string::npos) << calls[1].script;
  // What the tasks read is there before they start.
  EXPECT_TRUE(fs::exists(out / "policies" / "u4" / "policy.txt"));
  EXPECT_TRUE(fs::exists(out / "policies" / "u4" / "source_weights" / "midfielder_8.weights"));
}

TEST(SlurmPolicies, TheJobsPlayTheGamesOfTheSameMapPlayedLocally) {
  const StandInSlurm slurm;
  const fs::path local = slurm.root() / "local", cluster = slurm.root() / "cluster";
  const ProgramRun here = slurm.experiment("policies --jobs 2" + mapOptions(local));
  ASSERT_EQ(here.code, 0) << here.output;
  ASSERT_EQ(slurm.experiment("submit policies" + mapOptions(cluster) + " --slurm").code, 0);
  const auto outcomes = runJobs(slurm, slurm.calls());
  for (const auto& [key, outcome] : outcomes) EXPECT_TRUE(outcome.ok) << key << ":\n" << outcome.output;
  EXPECT_NE(outcomes.at("report").output.find("policies: wrote " + (cluster / "policies.md").string()), std::string::npos)
      << outcomes.at("report").output;
  expectSameMap(local, cluster);
}

TEST(SlurmPolicies, AKilledTaskIsReportedAndTheSameSubmitAgainPlaysOnlyIt) {
  const StandInSlurm slurm;
  const fs::path local = slurm.root() / "local", cluster = slurm.root() / "cluster";
  ASSERT_EQ(slurm.experiment("policies --jobs 2" + mapOptions(local)).code, 0);
  const std::string submit = "submit policies" + mapOptions(cluster) + " --slurm";
  ASSERT_EQ(slurm.experiment(submit).code, 0);
  const std::size_t first = slurm.calls().size();
  auto outcomes = runJobs(slurm, slurm.calls(), {"games:3"});  // u4's game 1
  EXPECT_FALSE(outcomes.at("games").ok);
  ASSERT_FALSE(outcomes.at("report").ok) << outcomes.at("report").output;
  const std::string& report = outcomes.at("report").output;
  EXPECT_NE(report.find("u4: games 1 (" + (cluster / "slurm" / "logs" / "games-*_T.out").string() + ", T = 3)"),
            std::string::npos)
      << report;
  EXPECT_EQ(report.find("random:"), std::string::npos) << report;
  EXPECT_FALSE(fs::exists(cluster / "policies.md"));

  const ProgramRun again = slurm.experiment(submit);
  ASSERT_EQ(again.code, 0) << again.output;
  const auto second = slurm.callsAfter(first);
  ASSERT_EQ(second.size(), 2u) << again.output;
  EXPECT_EQ(second[0].key(), "games");
  EXPECT_EQ(arrayTasks(second[0].script), (std::vector<int>{3}));
  EXPECT_EQ(second[1].valueOf("--dependency="), "afterany:" + second[0].id);
  outcomes = runJobs(slurm, second);
  for (const auto& [key, outcome] : outcomes) EXPECT_TRUE(outcome.ok) << key << ":\n" << outcome.output;
  expectSameMap(local, cluster);

  // Everything there: only the report.
  ASSERT_EQ(slurm.experiment(submit).code, 0);
  const auto third = slurm.callsAfter(first + second.size());
  ASSERT_EQ(third.size(), 1u);
  EXPECT_EQ(third[0].key(), "report");
  EXPECT_EQ(third[0].valueOf("--dependency="), "");
}

TEST(SlurmPolicies, ATaskIsAGameOfAPolicy) {
  const std::vector<std::string> map{"policies", "--out", "/tmp/map", "--policy", "u4=0,0,0,1,0", "--policy",
                                     "ones=1,1,1,1,1", "--games", "3"};
  const auto parsed = [&](std::vector<std::string> more) {
    std::vector<std::string> args = map;
    args.insert(args.end(), more.begin(), more.end());
    return parseCommandLine(args, kInstall);
  };
  // random (1-3), u4 (4-6), ones (7-9)
  for (const auto& [task, policy, game] : {std::tuple{1, "random", 1}, std::tuple{5, "u4", 2}, std::tuple{9, "ones", 3}}) {
    const auto c = parsed({"--part", "evaluation", "--eval-task", std::to_string(task)});
    const auto* p = std::get_if<PoliciesCommand>(&c);
    ASSERT_TRUE(p) << task;
    EXPECT_EQ(p->part, PoliciesPart::Evaluation);
    EXPECT_EQ(p->part_policy, policy);
    EXPECT_EQ(p->part_game, game);
  }
  const auto byName = parsed({"--part", "evaluation", "--eval-policy", "ones", "--eval-game", "2"});
  ASSERT_TRUE(std::holds_alternative<PoliciesCommand>(byName));
  EXPECT_EQ(std::get<PoliciesCommand>(byName).part_game, 2);
  EXPECT_EQ(std::get<PoliciesCommand>(parsed({"--part", "report"})).part, PoliciesPart::Report);
  for (const auto& bad : std::vector<std::vector<std::string>>{
           {"--part", "evaluation", "--eval-task", "10"},
           {"--part", "evaluation", "--eval-task", "0"},
           {"--part", "evaluation"},
           {"--part", "evaluation", "--eval-policy", "u4"},
           {"--part", "evaluation", "--eval-policy", "u5", "--eval-game", "1"},
           {"--part", "evaluation", "--eval-policy", "u4", "--eval-game", "4"},
           {"--part", "evaluation", "--eval-task", "2", "--eval-policy", "u4", "--eval-game", "1"},
           {"--eval-task", "2"},
           {"--part", "report", "--eval-game", "1"},
           {"--part", "learning"}})
    EXPECT_TRUE(std::holds_alternative<UsageError>(parsed(bad))) << bad[0] << " " << bad.back();
  std::vector<std::string> submit{"submit"};
  submit.insert(submit.end(), map.begin(), map.end());
  submit.push_back("--slurm");
  ASSERT_TRUE(std::holds_alternative<SubmitCommand>(parseCommandLine(submit, kInstall)));
  EXPECT_EQ(std::get<SubmitCommand>(parseCommandLine(submit, kInstall)).experiment, "policies");
  for (const std::string job_only : {"--eval-task=2", "--eval-policy=u4", "--part=report"}) {
    auto with = submit;
    with.push_back(job_only);
    EXPECT_TRUE(std::holds_alternative<UsageError>(parseCommandLine(with, kInstall))) << job_only;
  }
}

}  // namespace
}  // namespace pg::experiment
