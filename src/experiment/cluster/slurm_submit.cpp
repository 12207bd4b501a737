#include "experiment/cluster/slurm_submit.h"

#include <algorithm>
#include <cctype>
#include <ctime>
#include <map>
#include <set>
#include <sstream>
#include <string_view>

#include "experiment/cluster/program_output.h"
#include "experiment/util/files.h"

namespace pg::experiment {
namespace fs = std::filesystem;
namespace {

fs::path scriptOf(const Workflow& workflow, const WorkflowJob& job) {
  return workflow.folder / "scripts" / (job.key + ".sbatch");
}
fs::path jobList(const Workflow& workflow) { return workflow.folder / "jobs.txt"; }

// Job ids that jobs.txt lists ("ID KEY" lines).
std::map<std::string, std::string> submittedJobs(const Workflow& workflow) {
  std::map<std::string, std::string> jobs;
  std::istringstream in(readTextFile(jobList(workflow)));
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream words(line);
    std::string id, key;
    if (words >> id >> key) jobs[id] = key;
  }
  return jobs;
}

// The jobs of earlier submissions that squeue still shows ("ID KEY STATE" each); throws when squeue
// cannot tell.
std::vector<std::string> stillQueued(const Workflow& workflow) {
  const auto submitted = submittedJobs(workflow);
  if (submitted.empty()) return {};
  // %F: the job id, for an array the array's id (pending tasks and running ones alike).
  const ProgramOutput queue = runForOutput({"squeue", "--me", "--noheader", "--format=%F %T"});
  if (queue.exit_code != 0)
    throw std::runtime_error("squeue failed (exit code " + std::to_string(queue.exit_code) +
                             "), so it is unknown whether jobs of " + jobList(workflow).string() +
                             " still run; submit again when squeue works");
  std::vector<std::string> queued;
  std::set<std::string> seen;
  std::istringstream in(queue.out);
  for (std::string line; std::getline(in, line);) {
    std::istringstream words(line);
    std::string id, state;
    if (!(words >> id >> state)) continue;
    const auto it = submitted.find(id);
    if (it != submitted.end() && seen.insert(id).second) queued.push_back(id + " " + it->second + " " + state);
  }
  return queued;
}

std::string dependencyOf(const WorkflowJob& job, const std::map<std::string, std::string>& ids) {
  std::string dependency;
  for (const auto& [kind, keys] : {std::pair{"afterok", &job.after_ok}, std::pair{"afterany", &job.after_any}}) {
    std::string part;
    for (const auto& key : *keys)
      if (const auto it = ids.find(key); it != ids.end()) part += ":" + it->second;
    if (!part.empty()) dependency += (dependency.empty() ? "" : ",") + std::string(kind) + part;
  }
  return dependency;
}

std::string utcNow() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  ::gmtime_r(&now, &tm);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%d %H:%M:%S UTC", &tm);
  return text;
}

void requireNoWhitespace(const fs::path& path) {
  const std::string text = path.string();
  if (std::any_of(text.begin(), text.end(), [](unsigned char ch) { return std::isspace(ch); }))
    throw std::runtime_error("the run folder " + text + " has white space in its path, which #SBATCH lines cannot hold");
}

}  // namespace

std::string shellQuote(const std::string& word) {
  if (!word.empty() && std::all_of(word.begin(), word.end(), [](unsigned char ch) {
        return std::isalnum(ch) || std::string_view("/._-+=:,@%").find(static_cast<char>(ch)) != std::string_view::npos;
      }))
    return word;
  std::string quoted = "'";
  for (const char ch : word) quoted += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return quoted + "'";
}

std::string sbatchScript(const Workflow& workflow, const WorkflowJob& job, const JobLaunch& launch) {
  const fs::path logs = workflow.folder / "logs";
  std::ostringstream s;
  s << "#!/bin/bash\n"
    << "# " << job.description << ".\n"
    << "# Written by `experiment submit` (" << workflow.folder.string() << "); sbatch gets the dependencies, see jobs.txt.\n"
    << "#SBATCH --job-name=pg-" << workflow.name << "-" << job.key << "\n"
    << "#SBATCH --output=" << (logs / (job.key + (job.array.empty() ? "-%j.out" : "-%A_%a.out"))).string() << "\n"
    << "#SBATCH --ntasks=1\n"
    << "#SBATCH --cpus-per-task=" << job.cpus << "\n";
  if (!job.array.empty()) s << "#SBATCH --array=" << arraySpec(job.array) << "\n";
  s << "set -euo pipefail\n"
    << "cd " << shellQuote(launch.working_dir.string()) << "\n"
    << "echo \"job ${SLURM_JOB_ID:-?}" << (job.array.empty() ? "" : " task ${SLURM_ARRAY_TASK_ID:-?}")
    << " on $(hostname) from $(date -u '+%F %T') UTC\"\n"
    << "exec " << shellQuote(launch.program.string());
  for (const auto& word : job.command)
    s << ' ' << (word == kArrayTaskArgument ? std::string("\"$SLURM_ARRAY_TASK_ID\"") : shellQuote(word));
  s << "\n";
  return s.str();
}

int submitWorkflow(const Workflow& workflow, const SlurmOptions& options, const JobLaunch& launch, std::ostream& out,
                   std::ostream& log) {
  requireNoWhitespace(workflow.folder);
  if (!options.dry_run) {
    const auto queued = stillQueued(workflow);
    if (!queued.empty()) {
      log << "submit: jobs of the last submission of " << workflow.folder.string() << " are still in the queue:\n";
      std::string ids;
      for (const auto& line : queued) {
        log << "  " << line << "\n";
        ids += " " + line.substr(0, line.find(' '));
      }
      log << "wait until they have ended (squeue), or cancel them (scancel" << ids << "), then submit again\n";
      return 1;
    }
  }
  fs::create_directories(workflow.folder / "scripts");
  fs::create_directories(workflow.folder / "logs");
  std::map<std::string, std::string> ids;  // key -> job id
  std::ostringstream record;
  record << "# submitted " << utcNow() << (options.dry_run ? " (dry run: nothing submitted)" : "") << "\n";
  const auto keepRecord = [&] {
    if (options.dry_run) return;
    writeFileAtomically(jobList(workflow), readTextFile(jobList(workflow)) + record.str());
  };
  for (const auto& job : workflow.jobs) {
    const fs::path script = scriptOf(workflow, job);
    writeFileAtomically(script, sbatchScript(workflow, job, launch));
    fs::permissions(script, fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec,
                    fs::perm_options::add);
    std::vector<std::string> argv{"sbatch", "--parsable"};
    if (!options.partition.empty()) argv.push_back("--partition=" + options.partition);
    argv.insert(argv.end(), options.sbatch_args.begin(), options.sbatch_args.end());
    const std::string dependency = dependencyOf(job, ids);
    if (!dependency.empty()) argv.push_back("--dependency=" + dependency);
    if (!job.after_ok.empty() && !dependency.empty()) argv.push_back("--kill-on-invalid-dep=yes");
    argv.push_back(script.string());
    if (options.dry_run) {
      std::string line;
      for (const auto& word : argv) line += (line.empty() ? "" : " ") + shellQuote(word);
      out << line << "\n";
      ids[job.key] = "<" + job.key + ">";
      continue;
    }
    const ProgramOutput submitted = runForOutput(argv);
    const std::string id = submitted.out.substr(0, submitted.out.find_first_of(";\n"));
    if (submitted.exit_code != 0 || id.empty() ||
        !std::all_of(id.begin(), id.end(), [](unsigned char ch) { return std::isdigit(ch); })) {
      keepRecord();
      log << "submit: sbatch failed for " << job.key << " (exit code " << submitted.exit_code << ")\n";
      if (!ids.empty()) {
        std::string list;
        for (const auto& earlier : workflow.jobs)
          if (const auto it = ids.find(earlier.key); it != ids.end()) list += " " + it->second;
        log << "submit: submitted before it (listed in " << jobList(workflow).string() << "):" << list
            << "; take them back with: scancel" << list << "\n";
      }
      return 1;
    }
    ids[job.key] = id;
    record << id << ' ' << job.key << (job.array.empty() ? "" : " array=" + arraySpec(job.array)) << "\n";
  }
  keepRecord();
  out << (options.dry_run ? "would submit " : "submitted ") << workflow.jobs.size() << " jobs for "
      << workflow.folder.parent_path().string() << ":\n";
  std::string all;
  for (const auto& job : workflow.jobs) {
    const std::string& id = ids[job.key];
    all += (all.empty() ? "" : ",") + id;
    out << "  " << id << "  " << job.key;
    if (!job.array.empty()) out << " (tasks " << arraySpec(job.array) << ")";
    const std::string dependency = dependencyOf(job, ids);
    if (!dependency.empty()) out << ", " << dependency;
    out << "\n";
  }
  if (options.dry_run) {
    out << "scripts in " << (workflow.folder / "scripts").string() << "\n";
    return 0;
  }
  out << "follow: squeue -j " << all << "; output in " << (workflow.folder / "logs").string()
      << "; the report job fails naming any game that is missing, and the same submit again plays only those\n";
  return 0;
}

}  // namespace pg::experiment
