// `experiment submit table1 ... --slurm` against stand-in sbatch and squeue programs
// (slurm_stand_ins/): the job scripts, the dependency graph, the refusal while jobs are queued, and
// the jobs themselves, run here in the order the graph allows with the stand-in server and player,
// which must leave the same run as `experiment table1` played locally. A task that never ran must be
// named by the report job, and the same submit again must play only it.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "experiment/cluster/workflow.h"
#include "experiment/util/files.h"
#include "temp_dir.h"

namespace pg::experiment {
namespace fs = std::filesystem;
namespace {

struct ProgramRun {
  int code = -1;
  std::string output;
};

ProgramRun runShell(const std::string& command) {
  ProgramRun run;
  FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return run;
  char buffer[4096];
  while (const std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe)) run.output.append(buffer, n);
  const int status = ::pclose(pipe);
  run.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

// A small table1 on the stand-in programs: 3 learning games, 2 evaluation games at N = 0, 1, 3.
std::string table1Options(const fs::path& run) {
  return std::string(" --server ") + EXPERIMENT_FAKE_SERVER + " --player " + EXPERIMENT_FAKE_PLAYER +
         " --half-time 10 --timeout 20 --games-learn 3 --games-eval 2 --checkpoints 0,1,3 --seed 4 --out " + run.string();
}

struct SbatchCall {
  std::string id;
  std::vector<std::string> args;  // without "sbatch"
  std::string script;             // the script's text as sbatch got it
  bool has(const std::string& arg) const { return std::find(args.begin(), args.end(), arg) != args.end(); }
  std::string valueOf(const std::string& option) const {  // "--dependency=" -> what follows
    for (const auto& arg : args)
      if (arg.rfind(option, 0) == 0) return arg.substr(option.size());
    return "";
  }
  std::string key() const {  // from the script name, e.g. ".../scripts/eval-1.sbatch" -> "eval-1"
    return fs::path(args.back()).stem().string();
  }
};

class StandInSlurm {
 public:
  StandInSlurm() { fs::create_directories(folder()); }
  fs::path folder() const { return dir_.path() / "slurm"; }
  fs::path root() const { return dir_.path(); }

  ProgramRun experiment(const std::string& arguments) const {
    return runShell("cd " + root().string() + " && env STAND_IN_SLURM=" + folder().string() + " PATH=" +
                    SLURM_STAND_INS + ":$PATH " + EXPERIMENT_BINARY + " " + arguments);
  }
  // Every sbatch call so far, in order.
  std::vector<SbatchCall> calls() const {
    std::vector<SbatchCall> calls;
    std::istringstream in(readTextFile(folder() / "sbatch_calls.txt"));
    for (std::string line; std::getline(in, line);) {
      SbatchCall call;
      std::stringstream fields(line);
      std::getline(fields, call.id, '\t');
      for (std::string arg; std::getline(fields, arg, '\t');) call.args.push_back(arg);
      call.script = readTextFile(folder() / ("job_" + call.id + ".sbatch"));
      calls.push_back(call);
    }
    return calls;
  }
  void setQueue(const std::string& lines) const { writeFileAtomically(folder() / "queue.txt", lines); }

 private:
  TempDir dir_;
};

// The task ids of a script's "#SBATCH --array=1-2,5" line.
std::vector<int> arrayTasks(const std::string& script) {
  std::smatch m;
  if (!std::regex_search(script, m, std::regex(R"(#SBATCH --array=([0-9,-]+))"))) return {};
  std::vector<int> tasks;
  std::stringstream ranges(m[1].str());
  for (std::string range; std::getline(ranges, range, ',');) {
    const auto dash = range.find('-');
    const int first = std::stoi(range.substr(0, dash));
    const int last = dash == std::string::npos ? first : std::stoi(range.substr(dash + 1));
    for (int t = first; t <= last; ++t) tasks.push_back(t);
  }
  return tasks;
}

struct JobOutcome {
  bool ok = true;
  std::string output;
};

// Runs the submitted jobs as Slurm would, one at a time, each when its dependencies allow: afterok
// needs every task of those jobs to have succeeded (else the job is cancelled, as
// --kill-on-invalid-dep=yes asks), afterany only that they ended. `skip` ("eval-1:2") names array
// tasks that are killed before they play.
std::map<std::string, JobOutcome> runJobs(const StandInSlurm& slurm, const std::vector<SbatchCall>& calls,
                                          const std::vector<std::string>& skip = {}) {
  std::map<std::string, JobOutcome> by_id;
  std::map<std::string, JobOutcome> by_key;
  for (const auto& call : calls) {
    JobOutcome outcome;
    const std::string dependency = call.valueOf("--dependency=");
    std::stringstream parts(dependency);
    bool cancelled = false;
    for (std::string part; std::getline(parts, part, ',');) {
      std::stringstream ids(part);
      std::string kind;
      std::getline(ids, kind, ':');
      for (std::string id; std::getline(ids, id, ':');) {
        EXPECT_TRUE(by_id.count(id)) << "job " << call.id << " depends on " << id << ", which was not submitted before it";
        if (kind == "afterok" && !by_id[id].ok) cancelled = true;
      }
    }
    if (cancelled) {
      outcome.ok = false;
      outcome.output = "cancelled: a dependency failed";
    } else {
      const std::vector<int> tasks = arrayTasks(call.script);
      const fs::path script = slurm.folder() / ("job_" + call.id + ".sbatch");  // as sbatch got it
      for (const int task : tasks.empty() ? std::vector<int>{0} : tasks) {
        if (std::find(skip.begin(), skip.end(), call.key() + ":" + std::to_string(task)) != skip.end()) {
          outcome.ok = false;
          outcome.output += "task " + std::to_string(task) + " killed\n";
          continue;
        }
        const std::string env = "SLURM_JOB_ID=" + call.id + (tasks.empty() ? "" : " SLURM_ARRAY_TASK_ID=" + std::to_string(task));
        const ProgramRun run = runShell("env " + env + " bash " + script.string());
        outcome.ok = outcome.ok && run.code == 0;
        outcome.output += run.output;
      }
    }
    by_id[call.id] = outcome;
    by_key[call.key()] = outcome;
  }
  return by_key;
}

// The rows of a results file without the wall-clock column, sorted.
std::string rowsWithoutWallTime(const fs::path& csv) {
  std::istringstream in(readTextFile(csv));
  std::vector<std::string> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::stringstream fields(line);
    for (std::string cell; std::getline(fields, cell, ',');) cells.push_back(cell);
    if (cells.size() > 7) cells.erase(cells.begin() + 7);  // wall_seconds
    std::string row;
    for (const auto& cell : cells) row += cell + ",";
    rows.push_back(row);
  }
  std::sort(rows.begin(), rows.end());
  std::string text;
  for (const auto& row : rows) text += row + "\n";
  return text;
}

std::string withoutPath(std::string text, const std::string& path) {
  for (auto at = text.find(path); at != std::string::npos; at = text.find(path, at)) text.replace(at, path.size(), "RUN");
  return text;
}

// What a run folder must hold alike whether a cluster or one machine played it.
void expectSameRun(const fs::path& local, const fs::path& cluster) {
  EXPECT_EQ(rowsWithoutWallTime(local / "learn.csv"), rowsWithoutWallTime(cluster / "learn.csv"));
  for (const int n : {0, 1, 3}) {
    const fs::path eval = fs::path("eval") / std::to_string(n);
    EXPECT_NE(readTextFile(cluster / eval / "eval.csv").find("\n2,"), std::string::npos) << n;
    EXPECT_EQ(rowsWithoutWallTime(local / eval / "eval.csv"), rowsWithoutWallTime(cluster / eval / "eval.csv")) << n;
    EXPECT_EQ(withoutPath(readTextFile(local / eval / "eval_settings.txt"), local.string()),
              withoutPath(readTextFile(cluster / eval / "eval_settings.txt"), cluster.string()))
        << n;
    for (const int game : {1, 2})
      EXPECT_TRUE(fs::is_directory(cluster / eval / "games" / ("eval_00" + std::to_string(game)))) << n << " " << game;
    EXPECT_FALSE(fs::exists(cluster / eval / "tasks")) << n;
  }
  for (const int n : {1, 3}) {
    const fs::path weights = fs::path("checkpoints") / std::to_string(n) / "midfielder_8.weights";
    EXPECT_EQ(readTextFile(local / weights), readTextFile(cluster / weights)) << n;
    EXPECT_EQ(readTextFile(local / "eval" / std::to_string(n) / "weights" / "midfielder_8.weights"),
              readTextFile(cluster / "eval" / std::to_string(n) / "weights" / "midfielder_8.weights"));
  }
  EXPECT_EQ(readTextFile(local / "table1.csv"), readTextFile(cluster / "table1.csv"));
  EXPECT_FALSE(readTextFile(cluster / "table1.csv").empty());
  EXPECT_EQ(withoutPath(readTextFile(local / "table1.md"), local.string()),
            withoutPath(readTextFile(cluster / "table1.md"), cluster.string()));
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
  expectSameRun(local, cluster);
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
  expectSameRun(local, cluster);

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
      runShell("cd " + slurm.root().string() + " && env STAND_IN_SBATCH_FAIL=3 STAND_IN_SLURM=" + slurm.folder().string() +
               " PATH=" + SLURM_STAND_INS + ":$PATH " + EXPERIMENT_BINARY + " submit table1" + table1Options(run) + " --slurm");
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

TEST(SlurmWorkflow, ArraySpecsAreSlurmRanges) {
  EXPECT_EQ(arraySpec({1, 2, 3, 5, 7, 8, 9}), "1-3,5,7-9");
  EXPECT_EQ(arraySpec({4}), "4");
  EXPECT_EQ(arraySpec({}), "");
}

}  // namespace
}  // namespace pg::experiment
