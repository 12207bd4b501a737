#pragma once
// An experiment as a graph of batch jobs, independent of the scheduler: every job runs one
// `experiment` command line, possibly as an array of tasks, after other jobs of the graph.
// table1_workflow.h builds the graph of a table1; an experiment of several seeds or a policy map
// builds its own from the same pieces (slurm_submit.h submits any of them).
#include <filesystem>
#include <string>
#include <vector>

namespace pg::experiment {

// Where an array task's id goes in a job's command line.
inline constexpr const char* kArrayTaskArgument = "{task}";

struct WorkflowJob {
  std::string key;                   // unique in its workflow, also the script's name: "learning", "eval-10"
  std::string description;           // one line, for the script's comment and the summary
  std::vector<std::string> command;  // arguments of the experiment program; kArrayTaskArgument: the task id
  std::vector<int> array;            // the tasks' ids (here: game numbers); empty: a single job
  int cpus = 1;                      // CPUs of one job or task (a game: the server and 22 players)
  std::vector<std::string> after_ok;   // keys of jobs that must have succeeded first
  std::vector<std::string> after_any;  // keys of jobs that must have ended first, however they ended
};

struct Workflow {
  std::string name;               // short, for the jobs' names ("default" for runs/default)
  std::filesystem::path folder;   // scripts, job list and logs (RUN/slurm)
  std::vector<WorkflowJob> jobs;  // every job after the jobs it depends on
  const WorkflowJob* find(const std::string& key) const;
};

// "1-3,5,7-9": a sorted id list in Slurm's array syntax.
std::string arraySpec(const std::vector<int>& ids);

}  // namespace pg::experiment
