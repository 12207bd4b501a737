#pragma once
// Submits a workflow to Slurm: one sbatch script per job in the workflow's folder (scripts/KEY.sbatch),
// sbatch --parsable with the dependencies of the graph (afterok, afterany; a job whose afterok can no
// longer be met is cancelled, --kill-on-invalid-dep=yes, so that the report after it still runs), the
// job ids appended to jobs.txt, the jobs' output in logs/. Before anything is submitted, squeue must
// show none of the jobs jobs.txt lists: a workflow is submitted again only once its last submission
// has left the queue, so that no game is ever played by two jobs at once.
#include <filesystem>
#include <ostream>
#include <string>

#include "experiment/cli/command_line.h"
#include "experiment/cluster/workflow.h"

namespace pg::experiment {

struct JobLaunch {
  std::filesystem::path program;      // the experiment program every job runs
  std::filesystem::path working_dir;  // where every job starts
};

// The sbatch script of one job.
std::string sbatchScript(const Workflow& workflow, const WorkflowJob& job, const JobLaunch& launch);

// "'it''s'" style quoting for a POSIX shell: 'a b' -> 'a b', it's -> 'it'\''s'.
std::string shellQuote(const std::string& word);

// Writes the scripts and submits the jobs (or, dry_run, prints the sbatch calls); a summary and how
// to follow the jobs go to `out`. Returns 0 when every job was submitted, 1 otherwise (what was
// submitted before the failure is listed, with the scancel line that takes it back).
int submitWorkflow(const Workflow& workflow, const SlurmOptions& options, const JobLaunch& launch, std::ostream& out,
                   std::ostream& log);

}  // namespace pg::experiment
