// `experiment submit table1 ... --slurm` against stand-in sbatch and squeue programs
// (slurm_stand_ins/): the job scripts, the dependency graph, the refusal while jobs are queued, and
// the jobs themselves, run here in the order the graph allows with the stand-in server and player,
// which must leave the same run as `experiment table1` played locally. A task that never ran must be
// named by the report job, and the same submit again must play only it.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "experiment/cluster/workflow.h"
#include "experiment/util/files.h"
#include "fake_settings.h"
#include "stand_in_slurm.h"

namespace pg::experiment {
namespace fs = std::filesystem;
namespace {

using namespace testing;

// A small table1 on the stand-in programs: 3 learning games, 2 evaluation games at N = 0, 1, 3.
std::string table1Options(const fs::path& run) {
  return fakeGameOptions() + " --games-learn 3 --games-eval 2 --checkpoints 0,1,3 --seed 4 --out " + run.string();
}

TEST(SlurmSubmit, ATable1IsALearningJobAnEvaluationArrayPerCheckpointAndAReportAfterAll) {
  const StandInSlurm slurm;
  const fs::path run = slurm.root() / "run";
  const ProgramRun submitted = slurm.experiment("submit table1" + table1Options(run) +
                                               " --slurm --partition short --sbatch-arg=--time=00:30:00 --sbatch-arg --qos=low");
  ASSERT_EQ(submitted.code, 0) << submitted.output;
  const auto calls = slurm.calls();
  ASSERT_EQ(calls.size(), 5u) << submitted.output;
  std::vector<std::string> keys;
  for (const auto& call : calls) {
    keys.push_back(call.key());
    EXPECT_EQ(call.args.front(), "--parsable");
    EXPECT_TRUE(call.has("--partition=short") && call.has("--time=00:30:00") && call.has("--qos=low")) << call.key();
    EXPECT_EQ(fs::path(call.args.back()).parent_path(), run / "slurm" / "scripts");
    // Every job runs this table1's own command line, in the folder submit ran in.
    EXPECT_NE(call.script.find("\ncd " + slurm.root().string() + "\n"), std::string::npos) << call.script;
    EXPECT_NE(call.script.find(std::string("exec ") + EXPERIMENT_BINARY + " table1" + table1Options(run) + " --part "),
              std::string::npos)
        << call.script;
    EXPECT_NE(call.script.find("#SBATCH --job-name=pg-run-" + call.key() + "\n"), std::string::npos) << call.script;
    EXPECT_NE(call.script.find("#SBATCH --cpus-per-task=1\n"), std::string::npos) << call.script;
  }
  EXPECT_EQ(keys, (std::vector<std::string>{"learning", "eval-0", "eval-1", "eval-3", "report"}));
  const auto& learning = calls[0];
  EXPECT_EQ(learning.valueOf("--dependency="), "");
  EXPECT_NE(learning.script.find("--part learning\n"), std::string::npos);
  EXPECT_NE(learning.script.find("#SBATCH --output=" + (run / "slurm" / "logs" / "learning-%j.out").string() + "\n"),
            std::string::npos);
  EXPECT_TRUE(arrayTasks(learning.script).empty());
  // N = 0 needs no checkpoint: it starts at once; the other arrays wait for the learning job.
  EXPECT_EQ(calls[1].valueOf("--dependency="), "");
  EXPECT_FALSE(calls[1].has("--kill-on-invalid-dep=yes"));
  for (const std::size_t i : {2u, 3u}) {
    EXPECT_EQ(calls[i].valueOf("--dependency="), "afterok:" + learning.id);
    EXPECT_TRUE(calls[i].has("--kill-on-invalid-dep=yes"));
  }
  for (const std::size_t i : {1u, 2u, 3u}) {
    EXPECT_EQ(arrayTasks(calls[i].script), (std::vector<int>{1, 2})) << calls[i].script;
    const std::string n = calls[i].key().substr(5);
    EXPECT_NE(calls[i].script.find("--part evaluation --eval-n " + n + " --eval-game \"$SLURM_ARRAY_TASK_ID\"\n"),
              std::string::npos)
        << calls[i].script;
    EXPECT_NE(calls[i].script.find("#SBATCH --output=" + (run / "slurm" / "logs").string() + "/eval-" + n + "-%A_%a.out"),
              std::string::npos);
  }
  // The report waits for all of them, however they end.
  EXPECT_EQ(calls[4].valueOf("--dependency="),
            "afterany:" + calls[0].id + ":" + calls[1].id + ":" + calls[2].id + ":" + calls[3].id);
  EXPECT_NE(calls[4].script.find("--part report\n"), std::string::npos);
  const std::string jobs = readTextFile(run / "slurm" / "jobs.txt");
  for (const auto& call : calls) EXPECT_NE(jobs.find("\n" + call.id + " " + call.key()), std::string::npos) << jobs;
  EXPECT_NE(submitted.output.find("squeue -j " + calls[0].id + "," + calls[1].id), std::string::npos) << submitted.output;
}

TEST(SlurmSubmit, ADryRunWritesTheScriptsAndSubmitsNothing) {
  const StandInSlurm slurm;
  const fs::path run = slurm.root() / "run";
  const ProgramRun dry = slurm.experiment("submit table1" + table1Options(run) + " --slurm --dry-run");
  ASSERT_EQ(dry.code, 0) << dry.output;
  EXPECT_TRUE(slurm.calls().empty());
  EXPECT_FALSE(fs::exists(run / "slurm" / "jobs.txt"));
  EXPECT_TRUE(fs::exists(run / "slurm" / "scripts" / "eval-3.sbatch"));
  EXPECT_NE(dry.output.find("sbatch --parsable '--dependency=afterok:<learning>' --kill-on-invalid-dep=yes " +
                            (run / "slurm" / "scripts" / "eval-1.sbatch").string()),
            std::string::npos)
      << dry.output;
}

TEST(SlurmSubmit, TheJobsPlayTheGamesOfTheSameTable1PlayedLocally) {
  const StandInSlurm slurm;
  const fs::path local = slurm.root() / "local", cluster = slurm.root() / "cluster";
  const ProgramRun here = slurm.experiment("table1 --jobs 2" + table1Options(local));
  ASSERT_EQ(here.code, 0) << here.output;
  const ProgramRun submitted = slurm.experiment("submit table1" + table1Options(cluster) + " --slurm");
  ASSERT_EQ(submitted.code, 0) << submitted.output;
  const auto outcomes = runJobs(slurm, slurm.calls());
  for (const auto& [key, outcome] : outcomes) EXPECT_TRUE(outcome.ok) << key << ":\n" << outcome.output;
  EXPECT_NE(outcomes.at("report").output.find("table1: wrote " + (cluster / "table1.md").string()), std::string::npos)
      << outcomes.at("report").output;
  expectSameTable1Run(local, cluster, {0, 1, 3});
}

TEST(SlurmSubmit, AKilledTaskIsReportedAndTheSameSubmitAgainPlaysOnlyIt) {
  const StandInSlurm slurm;
  const fs::path local = slurm.root() / "local", cluster = slurm.root() / "cluster";
  ASSERT_EQ(slurm.experiment("table1 --jobs 2" + table1Options(local)).code, 0);
  const std::string submit = "submit table1" + table1Options(cluster) + " --slurm";
  ASSERT_EQ(slurm.experiment(submit).code, 0);
  const auto first_calls = slurm.calls();
  auto outcomes = runJobs(slurm, first_calls, {"eval-1:2"});
  EXPECT_FALSE(outcomes.at("eval-1").ok);
  ASSERT_TRUE(outcomes.at("report").ok == false) << outcomes.at("report").output;
  const std::string& report = outcomes.at("report").output;
  EXPECT_NE(report.find("N = 1: evaluation games 2 ("), std::string::npos) << report;
  EXPECT_EQ(report.find("N = 3:"), std::string::npos) << report;
  EXPECT_EQ(report.find("learning games"), std::string::npos) << report;
  EXPECT_FALSE(fs::exists(cluster / "table1.md"));

  // While a job of the last submission is in the queue, nothing is submitted.
  slurm.setQueue("77 RUNNING\n" + first_calls[2].id + " PENDING\n");
  const ProgramRun refused = slurm.experiment(submit);
  EXPECT_EQ(refused.code, 1) << refused.output;
  EXPECT_NE(refused.output.find(first_calls[2].id + " eval-1 PENDING"), std::string::npos) << refused.output;
  EXPECT_NE(refused.output.find("scancel " + first_calls[2].id), std::string::npos) << refused.output;
  EXPECT_EQ(refused.output.find("77 RUNNING"), std::string::npos) << refused.output;  // not a job of this run
  EXPECT_EQ(slurm.calls().size(), first_calls.size());

  // Once the queue has none of them, the same submit makes jobs for the missing game only.
  slurm.setQueue("77 RUNNING\n");
  const ProgramRun again = slurm.experiment(submit);
  ASSERT_EQ(again.code, 0) << again.output;
  const auto all_calls = slurm.calls();
  ASSERT_EQ(all_calls.size(), first_calls.size() + 2) << again.output;
  const std::vector<SbatchCall> second(all_calls.begin() + static_cast<long>(first_calls.size()), all_calls.end());
  EXPECT_EQ(second[0].key(), "eval-1");
  EXPECT_EQ(arrayTasks(second[0].script), (std::vector<int>{2}));
  EXPECT_EQ(second[0].valueOf("--dependency="), "");  // the learning is done: no learning job to wait for
  EXPECT_EQ(second[1].key(), "report");
  EXPECT_EQ(second[1].valueOf("--dependency="), "afterany:" + second[0].id);
  outcomes = runJobs(slurm, second);
  for (const auto& [key, outcome] : outcomes) EXPECT_TRUE(outcome.ok) << key << ":\n" << outcome.output;
  expectSameTable1Run(local, cluster, {0, 1, 3});

  // Everything there: a third submit has only the report to do.
  const ProgramRun third = slurm.experiment(submit);
  ASSERT_EQ(third.code, 0) << third.output;
  ASSERT_EQ(slurm.calls().size(), all_calls.size() + 1);
  EXPECT_EQ(slurm.calls().back().key(), "report");
  EXPECT_EQ(slurm.calls().back().valueOf("--dependency="), "");
}

TEST(SlurmSubmit, AFailedSbatchStopsTheSubmissionAndSaysWhatToTakeBack) {
  const StandInSlurm slurm;
  const fs::path run = slurm.root() / "run";
  const ProgramRun third_fails =
      slurm.experiment("submit table1" + table1Options(run) + " --slurm", "STAND_IN_SBATCH_FAIL=3");
  EXPECT_EQ(third_fails.code, 1) << third_fails.output;
  const auto calls = slurm.calls();
  ASSERT_EQ(calls.size(), 2u);
  EXPECT_NE(third_fails.output.find("sbatch failed for eval-1"), std::string::npos) << third_fails.output;
  EXPECT_NE(third_fails.output.find("scancel " + calls[0].id + " " + calls[1].id), std::string::npos)
      << third_fails.output;
  // The two that were submitted are on record, so a submit while they are queued is refused.
  const std::string jobs = readTextFile(run / "slurm" / "jobs.txt");
  EXPECT_NE(jobs.find(calls[0].id + " learning"), std::string::npos) << jobs;
  EXPECT_NE(jobs.find(calls[1].id + " eval-0"), std::string::npos) << jobs;
}

TEST(SlurmSubmit, OptionsThatOnlyJobsUseAreRefused) {
  const StandInSlurm slurm;
  const fs::path run = slurm.root() / "run";
  EXPECT_EQ(slurm.experiment("submit table1" + table1Options(run)).code, 2);  // no --slurm
  EXPECT_EQ(slurm.experiment("submit table1" + table1Options(run) + " --slurm --part report").code, 2);
  EXPECT_EQ(slurm.experiment("submit ablation --out " + run.string() + " --slurm").code, 2);
  EXPECT_EQ(slurm.experiment("table1" + table1Options(run) + " --part evaluation --eval-n 2 --eval-game 1").code, 2);
  EXPECT_EQ(slurm.experiment("table1" + table1Options(run) + " --part evaluation --eval-n 1").code, 2);
  EXPECT_TRUE(slurm.calls().empty());
}

// Whatever game options a user gives (the era, the profile, server arguments) every job gets them
// unchanged, since each runs the user's own command line.
TEST(SlurmSubmit, TheGameOptionsReachEveryJobAsTheyWereGiven) {
  const StandInSlurm slurm;
  const std::string game = fakeGameOptions() + " --era rcssserver-19 --profile passgrad --server-arg server::coach=false";
  const std::string table1 = " --games-learn 1 --games-eval 1 --checkpoints 0,1";
  const std::vector<std::string> experiments{"table1" + game + table1, "table1" + game + table1 + " --seeds 1,2",
                                             "policies" + game + " --policy u4=0,0,0,1,0 --games 1"};
  for (std::size_t k = 0; k < experiments.size(); ++k) {
    const std::string own = experiments[k] + " --out " + (slurm.root() / ("run" + std::to_string(k))).string();
    const std::size_t before = slurm.calls().size();
    const ProgramRun submitted = slurm.experiment("submit " + own + " --slurm");
    ASSERT_EQ(submitted.code, 0) << own << ":\n" << submitted.output;
    const auto calls = slurm.callsAfter(before);
    EXPECT_GE(calls.size(), 2u) << own;
    for (const auto& call : calls)
      EXPECT_NE(call.script.find(std::string("exec ") + EXPERIMENT_BINARY + " " + own + " --part"), std::string::npos)
          << call.script;
  }
}

TEST(SlurmWorkflow, ArraySpecsAreSlurmRanges) {
  EXPECT_EQ(arraySpec({1, 2, 3, 5, 7, 8, 9}), "1-3,5,7-9");
  EXPECT_EQ(arraySpec({4}), "4");
  EXPECT_EQ(arraySpec({}), "");
}

}  // namespace
}  // namespace pg::experiment
