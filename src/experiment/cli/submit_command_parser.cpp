// `experiment submit table1|policies ... --slurm`: the experiment's own command line, less the
// scheduler options, parsed as that experiment's; the jobs run it again as it was given.
#include "experiment/cli/command_parsers.h"
#include "experiment/cli/command_usage.h"
#include "experiment/cli/option_checks.h"

namespace pg::experiment::cli {
namespace fs = std::filesystem;
namespace {

constexpr const char* kSubmitHelp =
    "Submits the experiment as Slurm jobs and returns. table1: one learning job, one evaluation job array\n"
    "per checkpoint (a game per task; N > 0 after the learning job succeeded), and a report job after all\n"
    "of them, which writes table1.md / table1.csv and the figures, or fails naming what is missing; with\n"
    "--seeds that for every seed (OUT/seed_S), then a job writing seeds.md / seeds.csv / fig3_seeds.png.\n"
    "policies: one job array, a game per task (policy x game), and a report job writing policies.md /\n"
    "policies.csv. Submitted again, it submits only what is missing. Scripts, job ids, logs: OUT/slurm/.\n\n"
    "  --slurm             submit to Slurm (sbatch and squeue from PATH; the only scheduler so far)\n"
    "  --partition P       the partition of every job\n"
    "  --sbatch-arg A      one more sbatch option for every job, e.g. --sbatch-arg=--time=02:00:00\n"
    "  --dry-run           write the job scripts and print the sbatch calls, submit nothing\n";

// `arg` is `option` or `option=VALUE`.
bool isOption(const std::string& arg, const std::string& option) {
  return arg == option || arg.rfind(option + "=", 0) == 0;
}

// The value of the option at args[i]: after its '=', else the next argument (i moves on to it).
std::string optionValue(const std::vector<std::string>& args, std::size_t& i, const std::string& option) {
  const std::string& arg = args[i];
  if (arg.size() > option.size() && arg.compare(0, option.size() + 1, option + "=") == 0)
    return arg.substr(option.size() + 1);
  if (i + 1 >= args.size()) throw ParseFailure{option + " needs a value"};
  return args[++i];
}

// The options of the jobs that submit makes: each job gets its own, so the user gives none.
bool isJobOption(const std::string& arg) {
  return isOption(arg, "--part") || isOption(arg, "--eval-n") || isOption(arg, "--eval-game") ||
         isOption(arg, "--part-seed") || isOption(arg, "--eval-policy") || isOption(arg, "--eval-task");
}

// Takes the submit options out of args[1..] wherever they stand; the rest is the experiment's own
// command line. Returns whether --slurm was among them.
bool takeSubmitOptions(const std::vector<std::string>& args, SubmitCommand& c) {
  bool slurm = false;
  for (std::size_t i = 1; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (arg == "--slurm") slurm = true;
    else if (arg == "--dry-run") c.slurm.dry_run = true;
    else if (isOption(arg, "--partition")) c.slurm.partition = optionValue(args, i, "--partition");
    else if (isOption(arg, "--sbatch-arg")) c.slurm.sbatch_args.push_back(optionValue(args, i, "--sbatch-arg"));
    else if (isJobOption(arg)) throw ParseFailure{arg + " is for the jobs that submit makes, not for submit"};
    else c.experiment_args.push_back(arg);
  }
  return slurm;
}

}  // namespace

// `submit EXPERIMENT [its options] --slurm [--partition P] [--sbatch-arg A]... [--dry-run]`.
Command parseSubmit(const std::vector<std::string>& args, const InstallPaths& install) {
  if (args.empty() || args.front() == "--help" || args.front() == "-h")
    return HelpText{usageOf("submit") + "\n\n" + kSubmitHelp};
  const std::string experiment = args.front();
  if (experiment != "table1" && experiment != "policies")
    throw ParseFailure{"submit takes table1 (also with --seeds) or policies"};
  SubmitCommand c;
  c.experiment = experiment;
  if (!takeSubmitOptions(args, c)) throw ParseFailure{"submit needs --slurm (the only scheduler so far)"};
  Command parsed = experiment == "table1" ? parseTable1(c.experiment_args, install)
                                          : parsePolicies(c.experiment_args, install);
  if (auto* help = std::get_if<HelpText>(&parsed)) return *help;
  if (experiment == "table1") c.table1 = std::get<Table1Command>(parsed);
  else c.policies = std::get<PoliciesCommand>(parsed);
  c.program = install.bin_dir / "experiment";
  c.working_dir = fs::current_path();
  return c;
}

}  // namespace pg::experiment::cli
