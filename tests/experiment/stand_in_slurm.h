#pragma once
// Stand-in sbatch and squeue (slurm_stand_ins/) for tests of `experiment submit`: the experiment
// program run with them first in PATH, the sbatch calls they recorded, and the submitted jobs run
// here one after another in the order their dependencies allow, as Slurm would.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "experiment/util/files.h"
#include "result_rows.h"
#include "temp_dir.h"

namespace pg::experiment::testing {
namespace fs = std::filesystem;

struct ProgramRun {
  int code = -1;
  std::string output;
};

inline ProgramRun runShell(const std::string& command) {
  ProgramRun run;
  FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return run;
  char buffer[4096];
  while (const std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe)) run.output.append(buffer, n);
  const int status = ::pclose(pipe);
  run.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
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

  // `experiment ARGUMENTS` in root(), with the stand-ins first in PATH; `env`: more VAR=VALUE words.
  ProgramRun experiment(const std::string& arguments, const std::string& env = "") const {
    return runShell("cd " + root().string() + " && env " + env + " STAND_IN_SLURM=" + folder().string() + " PATH=" +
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
  // The calls after the first `first` of them (a later submission's).
  std::vector<SbatchCall> callsAfter(std::size_t first) const {
    const auto all = calls();
    return std::vector<SbatchCall>(all.begin() + static_cast<long>(std::min(first, all.size())), all.end());
  }
  void setQueue(const std::string& lines) const { writeFileAtomically(folder() / "queue.txt", lines); }

 private:
  TempDir dir_;
};

// The task ids of a script's "#SBATCH --array=1-2,5" line.
inline std::vector<int> arrayTasks(const std::string& script) {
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
inline std::map<std::string, JobOutcome> runJobs(const StandInSlurm& slurm, const std::vector<SbatchCall>& calls,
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


inline std::string withoutPath(std::string text, const std::string& path) {
  for (auto at = text.find(path); at != std::string::npos; at = text.find(path, at)) text.replace(at, path.size(), "RUN");
  return text;
}

// What a run folder must hold alike whether a cluster or one machine played it.
// `checkpoints`: the run's N values, each with `games` evaluation games.
inline void expectSameTable1Run(const fs::path& local, const fs::path& cluster, const std::vector<int>& checkpoints,
                                int games = 2) {
  EXPECT_EQ(rowsWithoutWallTime(local / "learn.csv"), rowsWithoutWallTime(cluster / "learn.csv"));
  for (const int n : checkpoints) {
    const fs::path eval = fs::path("eval") / std::to_string(n);
    EXPECT_NE(readTextFile(cluster / eval / "eval.csv").find("\n" + std::to_string(games) + ","), std::string::npos) << n;
    EXPECT_EQ(rowsWithoutWallTime(local / eval / "eval.csv"), rowsWithoutWallTime(cluster / eval / "eval.csv")) << n;
    EXPECT_EQ(withoutPath(readTextFile(local / eval / "eval_settings.txt"), local.string()),
              withoutPath(readTextFile(cluster / eval / "eval_settings.txt"), cluster.string()))
        << n;
    for (int game = 1; game <= games; ++game)
      EXPECT_TRUE(fs::is_directory(cluster / eval / "games" / ("eval_00" + std::to_string(game)))) << n << " " << game;
    EXPECT_FALSE(fs::exists(cluster / eval / "tasks")) << n;
  }
  for (const int n : checkpoints) {
    if (n == 0) continue;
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

// The "ID KEY" lines of the jobs.txt of a workflow folder, in submission order (comments left out).
inline std::vector<std::string> recordedJobs(const fs::path& workflow) {
  std::vector<std::string> jobs;
  std::istringstream in(readTextFile(workflow / "jobs.txt"));
  for (std::string line; std::getline(in, line);)
    if (!line.empty() && line[0] != '#') jobs.push_back(line);
  return jobs;
}

}  // namespace pg::experiment::testing
