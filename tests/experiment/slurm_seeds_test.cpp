// `experiment submit table1 --seeds ... --slurm` against the stand-in sbatch and squeue: every seed's
// jobs (a learning job, an evaluation array per N, its report) and a last job for the combined table;
// the jobs, run here in the order the graph allows, must leave what a local `table1 --seeds` leaves;
// a task that never ran is named by both reports, and the same submit again plays only it.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "experiment/util/files.h"
#include "fake_settings.h"
#include "stand_in_slurm.h"

namespace pg::experiment {
namespace fs = std::filesystem;
namespace {
using namespace testing;

// Two seeds of a small table1 on the stand-in programs: 2 learning games, 1 evaluation game at N = 0, 2.
std::string seedsOptions(const fs::path& out) {
  return fakeGameOptions() + " --games-learn 2 --games-eval 1 --checkpoints 0,2 --seeds 1,2 --out " + out.string();
}

void expectSameSeedsRun(const fs::path& local, const fs::path& cluster) {
  for (const int seed : {1, 2}) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const std::string folder = "seed_" + std::to_string(seed);
    expectSameTable1Run(local / folder, cluster / folder, {0, 2}, 1);
  }
  EXPECT_FALSE(readTextFile(cluster / "seeds.csv").empty());
  EXPECT_EQ(readTextFile(local / "seeds.csv"), readTextFile(cluster / "seeds.csv"));
  EXPECT_EQ(readTextFile(local / "seeds.md"), readTextFile(cluster / "seeds.md"));
  EXPECT_EQ(readTextFile(local / "figures_seeds" / "weights_seed2_mf_8.dat"),
            readTextFile(cluster / "figures_seeds" / "weights_seed2_mf_8.dat"));
}

TEST(SlurmSeeds, EverySeedGetsItsTable1JobsAndALastJobWritesTheCombinedTable) {
  const StandInSlurm slurm;
  const fs::path out = slurm.root() / "seeds";
  const ProgramRun submitted = slurm.experiment("submit table1" + seedsOptions(out) + " --slurm --partition short");
  ASSERT_EQ(submitted.code, 0) << submitted.output;
  const auto calls = slurm.calls();
  std::vector<std::string> keys;
  for (const auto& call : calls) keys.push_back(call.key());
  ASSERT_EQ(keys, (std::vector<std::string>{"seed1-learning", "seed1-eval-0", "seed1-eval-2", "seed1-report",
                                            "seed2-learning", "seed2-eval-0", "seed2-eval-2", "seed2-report",
                                            "seeds-report"}))
      << submitted.output;
  for (const auto& call : calls) {
    EXPECT_TRUE(call.has("--partition=short")) << call.key();
    EXPECT_EQ(fs::path(call.args.back()).parent_path(), out / "slurm" / "scripts");
    EXPECT_NE(call.script.find("#SBATCH --job-name=pg-seeds-" + call.key() + "\n"), std::string::npos) << call.script;
  }
  for (std::size_t first : {0u, 4u}) {
    const std::string seed = first == 0 ? "1" : "2";
    const auto& learning = calls[first];
    // Each job runs the user's own command line (--seeds included) and names its seed.
    const std::string own = std::string("exec ") + EXPERIMENT_BINARY + " table1" + seedsOptions(out) + " --part-seed " + seed;
    EXPECT_NE(learning.script.find(own + " --part learning\n"), std::string::npos) << learning.script;
    EXPECT_EQ(learning.valueOf("--dependency="), "");
    EXPECT_EQ(calls[first + 1].valueOf("--dependency="), "");  // N = 0 needs no checkpoint
    EXPECT_EQ(calls[first + 2].valueOf("--dependency="), "afterok:" + learning.id);
    EXPECT_TRUE(calls[first + 2].has("--kill-on-invalid-dep=yes"));
    for (const std::size_t k : {first + 1, first + 2}) {
      EXPECT_EQ(arrayTasks(calls[k].script), (std::vector<int>{1})) << calls[k].script;
      EXPECT_NE(calls[k].script.find(own + " --part evaluation --eval-n "), std::string::npos) << calls[k].script;
      EXPECT_NE(calls[k].script.find("#SBATCH --output=" + (out / "slurm" / "logs").string() + "/seed" + seed + "-eval-"),
                std::string::npos);
    }
    EXPECT_EQ(calls[first + 3].valueOf("--dependency="),
              "afterany:" + learning.id + ":" + calls[first + 1].id + ":" + calls[first + 2].id);
    EXPECT_NE(calls[first + 3].script.find(own + " --part report\n"), std::string::npos) << calls[first + 3].script;
  }
  std::string all;
  for (std::size_t k = 0; k < 8; ++k) all += ":" + calls[k].id;
  EXPECT_EQ(calls[8].valueOf("--dependency="), "afterany" + all);
  EXPECT_NE(calls[8].script.find(std::string("exec ") + EXPERIMENT_BINARY + " table1" + seedsOptions(out) + " --part report\n"),
            std::string::npos)
      << calls[8].script;
  EXPECT_EQ(recordedJobs(out / "slurm").size(), 9u);
}

TEST(SlurmSeeds, TheJobsPlayTheGamesOfTheSameTable1SeedsPlayedLocally) {
  const StandInSlurm slurm;
  const fs::path local = slurm.root() / "local", cluster = slurm.root() / "cluster";
  const ProgramRun here = slurm.experiment("table1 --jobs 2" + seedsOptions(local));
  ASSERT_EQ(here.code, 0) << here.output;
  ASSERT_EQ(slurm.experiment("submit table1" + seedsOptions(cluster) + " --slurm").code, 0);
  const auto outcomes = runJobs(slurm, slurm.calls());
  for (const auto& [key, outcome] : outcomes) EXPECT_TRUE(outcome.ok) << key << ":\n" << outcome.output;
  EXPECT_NE(outcomes.at("seeds-report").output.find("table1: wrote " + (cluster / "seeds.md").string()), std::string::npos)
      << outcomes.at("seeds-report").output;
  expectSameSeedsRun(local, cluster);
}

TEST(SlurmSeeds, AKilledTaskIsNamedByBothReportsAndTheSameSubmitAgainPlaysOnlyIt) {
  const StandInSlurm slurm;
  const fs::path local = slurm.root() / "local", cluster = slurm.root() / "cluster";
  ASSERT_EQ(slurm.experiment("table1 --jobs 2" + seedsOptions(local)).code, 0);
  const std::string submit = "submit table1" + seedsOptions(cluster) + " --slurm";
  ASSERT_EQ(slurm.experiment(submit).code, 0);
  const std::size_t first = slurm.calls().size();
  auto outcomes = runJobs(slurm, slurm.calls(), {"seed2-eval-2:1"});
  for (const std::string ok : {"seed1-learning", "seed1-eval-0", "seed1-eval-2", "seed1-report", "seed2-learning"})
    EXPECT_TRUE(outcomes.at(ok).ok) << ok << ":\n" << outcomes.at(ok).output;
  const std::string logs = (cluster / "slurm" / "logs").string();
  EXPECT_FALSE(outcomes.at("seed2-report").ok);
  EXPECT_NE(outcomes.at("seed2-report").output.find("N = 2: evaluation games 1 (" + logs + "/seed2-eval-2-*_K.out"),
            std::string::npos)
      << outcomes.at("seed2-report").output;
  EXPECT_FALSE(outcomes.at("seeds-report").ok);
  const std::string& combined = outcomes.at("seeds-report").output;
  EXPECT_NE(combined.find("seed 2, N = 2: evaluation games 1 ("), std::string::npos) << combined;
  EXPECT_EQ(combined.find("seed 1,"), std::string::npos) << combined;
  EXPECT_TRUE(fs::exists(cluster / "seed_1" / "table1.md"));
  EXPECT_FALSE(fs::exists(cluster / "seed_2" / "table1.md"));
  EXPECT_FALSE(fs::exists(cluster / "seeds.md"));

  // Seed 1 is complete and reported: only seed 2's missing game, its report and the combined table.
  const ProgramRun again = slurm.experiment(submit);
  ASSERT_EQ(again.code, 0) << again.output;
  const auto second = slurm.callsAfter(first);
  std::vector<std::string> keys;
  for (const auto& call : second) keys.push_back(call.key());
  ASSERT_EQ(keys, (std::vector<std::string>{"seed2-eval-2", "seed2-report", "seeds-report"}))
      << again.output << "\nseed 2's learning job the first time:\n" << outcomes.at("seed2-learning").output;
  EXPECT_EQ(arrayTasks(second[0].script), (std::vector<int>{1}));
  EXPECT_EQ(second[0].valueOf("--dependency="), "");  // seed 2's learning is done
  EXPECT_EQ(second[1].valueOf("--dependency="), "afterany:" + second[0].id);
  EXPECT_EQ(second[2].valueOf("--dependency="), "afterany:" + second[0].id + ":" + second[1].id);
  outcomes = runJobs(slurm, second);
  for (const auto& [key, outcome] : outcomes) EXPECT_TRUE(outcome.ok) << key << ":\n" << outcome.output;
  expectSameSeedsRun(local, cluster);

  // Everything there: a third submit has only the combined table to write.
  ASSERT_EQ(slurm.experiment(submit).code, 0);
  const auto third = slurm.callsAfter(first + second.size());
  ASSERT_EQ(third.size(), 1u);
  EXPECT_EQ(third[0].key(), "seeds-report");
  EXPECT_EQ(third[0].valueOf("--dependency="), "");
}

TEST(SlurmSeeds, APartOfASeedsRunNamesItsSeed) {
  const StandInSlurm slurm;
  const fs::path out = slurm.root() / "seeds";
  const std::string table1 = "table1" + seedsOptions(out);
  EXPECT_EQ(slurm.experiment(table1 + " --part learning").code, 2);                 // which seed?
  EXPECT_EQ(slurm.experiment(table1 + " --part learning --part-seed 3").code, 2);   // not one of --seeds
  EXPECT_EQ(slurm.experiment(table1 + " --part-seed 1").code, 2);                   // no --part
  EXPECT_EQ(slurm.experiment("table1" + fakeGameOptions() + " --out " + out.string() + " --part report --part-seed 1").code,
            2);  // no --seeds
  EXPECT_EQ(slurm.experiment("submit " + table1 + " --slurm --part-seed 1").code, 2);
  EXPECT_FALSE(fs::exists(out / "seed_1"));
  // The combined report of an unplayed run names every game of every seed.
  const ProgramRun report = slurm.experiment(table1 + " --part report");
  EXPECT_EQ(report.code, 1) << report.output;
  EXPECT_NE(report.output.find("seed 1, learning games 1-2 ("), std::string::npos) << report.output;
  EXPECT_NE(report.output.find("seed 2, N = 0: evaluation games 1 ("), std::string::npos) << report.output;
  EXPECT_TRUE(slurm.calls().empty());
}

}  // namespace
}  // namespace pg::experiment
