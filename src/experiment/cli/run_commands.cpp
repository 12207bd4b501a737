#include "experiment/cli/run_commands.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <iostream>

#include "experiment/ablation/ablation_run.h"
#include "experiment/cli/policies_plan.h"
#include "experiment/cli/table1_plan.h"
#include "experiment/cluster/evaluation_tasks.h"
#include "experiment/cluster/policies_workflow.h"
#include "experiment/cluster/seeds_workflow.h"
#include "experiment/cluster/slurm_submit.h"
#include "experiment/cluster/table1_workflow.h"
#include "experiment/policies/policy_map.h"
#include "experiment/policies/policy_map_report.h"
#include "experiment/seeds/seed_runs.h"
#include "experiment/seeds/seeds_report.h"
#include "experiment/report/run_report.h"
#include "experiment/results/merge.h"
#include "experiment/series/profile_file.h"
#include "experiment/series/server_era.h"
#include "experiment/results/results_file.h"
#include "experiment/run/interrupt.h"
#include "experiment/series/evaluation_series.h"
#include "experiment/series/learning_series.h"
#include "experiment/series/table1_series.h"

namespace pg::experiment {
namespace fs = std::filesystem;
namespace {

// One series command per run folder at a time: a second one would fight over the same files.
class RunFolderLock {
 public:
  explicit RunFolderLock(const fs::path& folder) {
    fs::create_directories(folder);
    const fs::path file = folder / ".experiment.lock";
    fd_ = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0 || ::flock(fd_, LOCK_EX | LOCK_NB) != 0)
      throw std::runtime_error("another experiment is running in " + folder.string() + " (" + file.string() + ")");
  }
  ~RunFolderLock() {
    if (fd_ >= 0) ::close(fd_);
  }
  RunFolderLock(const RunFolderLock&) = delete;
  RunFolderLock& operator=(const RunFolderLock&) = delete;

 private:
  int fd_ = -1;
};

void requireProgram(const fs::path& program, const char* what) {
  if (::access(program.c_str(), X_OK) != 0)
    throw std::runtime_error(std::string(what) + " " + program.string() + " is missing or not executable");
}

PortAllocator makePorts() { return PortAllocator(defaultFirstPort(), 60000); }

int play(const PlayCommand& c, std::ostream& out, std::ostream& log, const ProgramCheck& check_programs) {
  check_programs(c.game);
  GameSpec spec;
  spec.server = c.game.server;
  spec.player = c.game.player;
  spec.working_dir = c.game.working_dir;
  spec.left = c.left;
  spec.right = c.right;
  for (TeamSetup* team : {&spec.left, &spec.right}) {
    if (!c.game.profile.empty()) team->extra_args.insert(team->extra_args.end(), {"--profile", c.game.profile.string()});
    team->extra_args.insert(team->extra_args.end(), c.game.player_args.begin(), c.game.player_args.end());
    team->extra_args.insert(team->extra_args.end(), {"--log-dir", c.out.string()});
  }
  spec.seed = c.seed;
  spec.half_time = c.game.half_time;
  spec.out_dir = c.out;
  spec.timeout = c.game.timeout;
  setServerArguments(spec, c.game);
  PortAllocator ports = makePorts();
  const GameOutcome outcome = playGame(spec, ports, [] { return InterruptFlag::raised(); });
  const FinalScore& s = outcome.score;
  out << s.left_team << ' ' << s.left_score << " - " << s.right_score << ' ' << s.right_team << std::endl;
  GameRecord record;
  record.game = c.game_number;
  record.subject_side = c.subject_side;
  record.left_team = s.left_team;
  record.right_team = s.right_team;
  record.left_score = s.left_score;
  record.right_score = s.right_score;
  record.cycles = s.cycle;
  record.wall_seconds = outcome.wall_seconds;
  record.seed = c.seed;
  writeResults(c.out / "result.csv", evaluationCsvHeader(), {record});
  log << "play: score from the " << outcome.score_source << ", " << s.cycle << " cycles, "
      << static_cast<long>(outcome.wall_seconds) << " s";
  if (outcome.rcg) log << ", game log " << outcome.rcg->string();
  log << ", result row " << (c.out / "result.csv").string() << "\n";
  return 0;
}

LearningConfig learningConfig(const fs::path& out, int games, std::uint64_t seed, std::vector<int> checkpoints,
                              const GameSettings& game) {
  LearningConfig config;
  config.out = out;
  config.games = games;
  config.seed = seed;
  config.checkpoints = std::move(checkpoints);
  config.game = game;
  return config;
}

int learn(const LearnCommand& c, std::ostream& log, const ProgramCheck& check_programs) {
  check_programs(c.game);
  const RunFolderLock lock(c.out);
  if (c.jobs_given) log << "learn: --jobs is ignored, learning games run one after another\n";
  LearningConfig config = learningConfig(c.out, c.games, c.seed, c.checkpoints, c.game);
  config.temperature = c.temperature;
  config.learning_rate = c.learning_rate;
  config.reward_baseline = c.reward_baseline;
  config.reward = c.reward;
  PortAllocator ports = makePorts();
  const auto records = runLearning(config, ports, log);
  const SeriesSummary s = summarize(records);
  log << "learn: " << s.games << " games, learning team " << formatWdl(s) << " goals " << formatGoals(s) << "; "
      << LearningLayout(c.out).results().string() << "\n";
  return 0;
}

EvaluationConfig evaluationConfig(const EvaluateCommand& c) {
  EvaluationConfig config;
  static_cast<GreedyPlay&>(config) = c;
  config.out = c.out;
  config.weights = c.weights;
  return config;
}

int evaluate(const EvaluateCommand& c, std::ostream& log, const ProgramCheck& check_programs) {
  check_programs(c.game);
  const RunFolderLock lock(c.out);
  PortAllocator ports = makePorts();
  const auto records = runEvaluation(evaluationConfig(c), ports, log);
  const SeriesSummary s = summarize(records);
  log << "evaluate: " << s.games << " games, evaluated team " << formatWdl(s) << " goals " << formatGoals(s) << "; "
      << evaluationResults(c.out).string() << "\n";
  return 0;
}

// Moves the finished cluster tasks of every evaluation into its series.
void collectTasks(const Table1Plan& plan, std::ostream& log) {
  for (const auto& planned : plan.evaluations) {
    const auto moved = collectEvaluationTasks(planned.evaluation);
    if (!moved.empty())
      log << "table1: " << moved.size() << " evaluation games of N = " << planned.n << " collected from "
          << (planned.evaluation.out / "tasks").string() << "\n";
  }
}

// Where the report of a run names the logs of its missing games: the jobs of RUN/slurm, or, for a
// seed of `table1 --seeds`, the jobs "seedS-..." of OUT/slurm.
struct JobLogs {
  fs::path folder;
  std::string prefix;
};

// --part report: what the cluster jobs left, collected; the report only when nothing is missing.
int table1Report(const Table1Command& c, const Table1Plan& plan, const JobLogs& logs, std::ostream& log) {
  collectTasks(plan, log);
  const auto missing = missingTable1Games(plan, logs.folder, logs.prefix);
  if (!missing.empty()) {
    log << "table1: " << c.out.string() << " is not complete, so no report was written; missing:\n";
    for (const auto& line : missing) log << "  " << line << "\n";
    log << "table1: submit the same command again to play only these (or run the same table1 here)\n";
    return 1;
  }
  for (const auto& file : writeRunReport(c.out, c.checkpoints, log)) log << "table1: wrote " << file.string() << "\n";
  return 0;
}

// One table1 run, the whole of it or one --part: `c` names its folder and base seed. table1() has
// checked the programs.
int table1Run(const Table1Command& c, std::ostream& log, const std::string& heading, const JobLogs& logs) {
  Table1Plan plan = table1Plan(c);
  PortAllocator ports = makePorts();
  if (c.part == Table1Part::Evaluation) {
    // One game in a folder of its own (cluster tasks of one series run at once, maybe on many nodes).
    const PlannedEvaluation* planned = plan.evaluationOf(c.part_n);
    const EvaluationConfig task = evaluationTask(planned->evaluation, c.part_game);
    const RunFolderLock lock(task.out);
    if (evaluationTaskFinished(planned->evaluation, c.part_game) ||
        hasGame(loadResults(evaluationResults(planned->evaluation.out), evaluationCsvHeader()), c.part_game)) {
      log << heading << ": evaluation game " << c.part_game << " of N = " << c.part_n << " is already played\n";
      return 0;
    }
    runEvaluation(task, ports, log);
    return 0;
  }
  const RunFolderLock lock(c.out);
  switch (c.part) {
    case Table1Part::Learning:
      runLearning(plan.learning, ports, log);
      return 0;
    case Table1Part::Report:
      return table1Report(c, plan, logs, log);
    default:
      break;
  }
  collectTasks(plan, log);  // games a cluster played count here too
  runTable1Games(plan.learning, plan.evaluations, c.jobs, ports, log, heading);
  for (const auto& file : writeRunReport(c.out, c.checkpoints, log)) log << heading << ": wrote " << file.string() << "\n";
  return 0;
}

// --seeds --part report without --part-seed: the combined table, once every seed's run is complete.
int seedsReport(const Table1Command& c, std::ostream& log) {
  const RunFolderLock lock(c.out);
  std::vector<std::string> missing;
  for (const int seed : c.seeds) {
    const Table1Plan plan = table1Plan(seedCommand(c, seed));
    collectTasks(plan, log);
    for (const auto& line : missingTable1Games(plan, c.out / "slurm" / "logs", seedJobPrefix(seed)))
      missing.push_back("seed " + std::to_string(seed) + ", " + line);
  }
  if (!missing.empty()) {
    log << "table1: " << c.out.string() << " is not complete, so no combined table was written; missing:\n";
    for (const auto& line : missing) log << "  " << line << "\n";
    log << "table1: submit the same command again to play only these (or run the same table1 --seeds here)\n";
    return 1;
  }
  for (const int seed : c.seeds) {  // a seed whose own report job failed for another reason
    const Table1Command one = seedCommand(c, seed);
    if (!fs::exists(one.out / "table1.md"))
      for (const auto& file : writeRunReport(one.out, one.checkpoints, log)) log << "table1: wrote " << file.string() << "\n";
  }
  for (const auto& file : writeSeedsReport(c.out, c.seeds, c.checkpoints, log))
    log << "table1: wrote " << file.string() << "\n";
  return 0;
}

int table1(const Table1Command& c, std::ostream& log, const ProgramCheck& check_programs) {
  // Once for the whole command: every seed's run plays with the same settings. A report plays no game.
  if (c.part != Table1Part::Report) check_programs(c.game);
  if (c.seeds.empty()) return table1Run(c, log, "table1", JobLogs{c.out / "slurm" / "logs", ""});
  if (c.part != Table1Part::Whole) {
    if (c.part_seed == 0) return seedsReport(c, log);
    return table1Run(seedCommand(c, c.part_seed), log, "table1 seed " + std::to_string(c.part_seed),
                     JobLogs{c.out / "slurm" / "logs", seedJobPrefix(c.part_seed)});
  }
  const RunFolderLock lock(c.out);
  // Independent runs one after another (each already keeps `jobs` games going); the combined table
  // after each, so that it can be read while the next seed learns. The last one is the final table.
  std::vector<fs::path> written;
  for (std::size_t k = 0; k < c.seeds.size(); ++k) {
    const int seed = c.seeds[k];
    const Table1Command one = seedCommand(c, seed);
    log << "table1: seed " << seed << " (" << k + 1 << " of " << c.seeds.size() << "), base seed " << one.seed
        << ", in " << one.out.string() << "\n";
    table1Run(one, log, "table1 seed " + std::to_string(seed), JobLogs{});
    written = writeSeedsReport(c.out, c.seeds, c.checkpoints, log);
  }
  for (const auto& file : written) log << "table1: wrote " << file.string() << "\n";
  return 0;
}

// --part evaluation: one game of one policy, as a one-game series of its own.
int policyGame(const PolicyMapConfig& config, const PoliciesCommand& c, std::ostream& log) {
  const auto policy = std::find_if(config.policies.begin(), config.policies.end(),
                                   [&](const PolicySpec& p) { return p.name == c.part_policy; });
  const EvaluationConfig series = policyEvaluation(config, *policy);
  const EvaluationConfig task = evaluationTask(series, c.part_game);
  const RunFolderLock lock(task.out);
  if (evaluationTaskFinished(series, c.part_game) ||
      hasGame(loadResults(evaluationResults(series.out), evaluationCsvHeader()), c.part_game)) {
    log << "policies: game " << c.part_game << " of " << c.part_policy << " is already played\n";
    return 0;
  }
  log << "policies: " << c.part_policy << " (" << describePolicy(*policy) << "), game " << c.part_game << " of "
      << config.games << "\n";
  PortAllocator ports = makePorts();
  runEvaluation(task, ports, log);
  return 0;
}

// --part report: the tasks collected; policies.md and policies.csv only when no game is missing.
int policiesReport(const PolicyMapConfig& config, std::ostream& log) {
  for (const PolicySpec& policy : config.policies) {
    const auto moved = collectEvaluationTasks(policyEvaluation(config, policy));
    if (!moved.empty()) log << "policies: " << moved.size() << " games of " << policy.name << " collected\n";
  }
  const auto missing = missingPolicyMapGames(config, config.out / "slurm" / "logs");
  if (!missing.empty()) {
    log << "policies: " << config.out.string() << " is not complete, so no report was written; missing:\n";
    for (const auto& line : missing) log << "  " << line << "\n";
    log << "policies: submit the same command again to play only these (or run the same policies here)\n";
    return 1;
  }
  for (const auto& file : writePolicyMapReport(config.out, config.policies))
    log << "policies: wrote " << file.string() << "\n";
  return 0;
}

int policies(const PoliciesCommand& c, std::ostream& log, const ProgramCheck& check_programs) {
  const PolicyMapConfig config = policyMapConfig(c);
  if (c.part == PoliciesPart::Evaluation) {
    check_programs(c.game);
    return policyGame(config, c, log);
  }
  const RunFolderLock lock(c.out);
  if (c.part == PoliciesPart::Report) return policiesReport(config, log);
  check_programs(c.game);
  PortAllocator ports = makePorts();
  for (const auto& file : runPolicyMap(config, ports, log)) log << "policies: wrote " << file.string() << "\n";
  return 0;
}

int submit(const SubmitCommand& c, std::ostream& out, std::ostream& log, const ProgramCheck& check_programs) {
  const JobLaunch launch{c.program, c.working_dir};
  if (c.experiment == "policies") {
    if (!c.slurm.dry_run) check_programs(c.policies.game);
    return submitWorkflow(policiesWorkflow(policyMapConfig(c.policies), c.experiment_args), c.slurm, launch, out, log);
  }
  if (!c.slurm.dry_run) check_programs(c.table1.game);
  if (!c.table1.seeds.empty())
    return submitWorkflow(seedsWorkflow(c.table1, c.experiment_args), c.slurm, launch, out, log);
  return submitWorkflow(table1Workflow(table1Plan(c.table1), c.experiment_args), c.slurm, launch, out, log);
}

int ablation(const AblationCommand& c, std::ostream& log, const ProgramCheck& check_programs) {
  check_programs(c.game);
  requireProfile(c.other_profile);
  const RunFolderLock lock(c.out);
  AblationConfig config;
  config.out = c.out;
  config.profile_name = c.profile_name;
  config.profile_file = c.game.profile;
  config.other_name = c.other_name;
  config.other_file = c.other_profile;
  config.games_learn = c.games_learn;
  config.games_eval = c.games_eval;
  config.checkpoint = c.checkpoint;
  config.jobs = c.jobs;
  config.seed = c.seed;
  config.reward = c.reward;
  config.game = c.game;
  PortAllocator ports = makePorts();
  for (const auto& file : runAblation(config, ports, log)) log << "ablation: wrote " << file.string() << "\n";
  return 0;
}

int report(const ReportCommand& c, std::ostream& log) {
  if (c.seeds.empty()) {
    for (const auto& file : writeRunReport(c.out, c.checkpoints, log)) log << "report: wrote " << file.string() << "\n";
    return 0;
  }
  for (const int seed : c.seeds)
    for (const auto& file : writeRunReport(seedFolder(c.out, seed), c.checkpoints, log))
      log << "report: wrote " << file.string() << "\n";
  for (const auto& file : writeSeedsReport(c.out, c.seeds, c.checkpoints, log))
    log << "report: wrote " << file.string() << "\n";
  return 0;
}

int merge(const MergeCommand& c, std::ostream& log) {
  const std::string header = csvHeader(c.side_column);
  const auto rows = mergeResults(c.inputs, header);
  writeResults(c.out, header, rows);
  log << "merge: " << rows.size() << " games from " << c.inputs.size() << " files into " << c.out.string() << "\n";
  return 0;
}

struct Dispatch {
  std::ostream& out;
  std::ostream& log;
  const ProgramCheck& check;
  int operator()(const PlayCommand& c) const { return play(c, out, log, check); }
  int operator()(const LearnCommand& c) const { return learn(c, log, check); }
  int operator()(const EvaluateCommand& c) const { return evaluate(c, log, check); }
  int operator()(const Table1Command& c) const { return table1(c, log, check); }
  int operator()(const AblationCommand& c) const { return ablation(c, log, check); }
  int operator()(const PoliciesCommand& c) const { return policies(c, log, check); }
  int operator()(const ReportCommand& c) const { return report(c, log); }
  int operator()(const MergeCommand& c) const { return merge(c, log); }
  int operator()(const SubmitCommand& c) const { return submit(c, out, log, check); }
  int operator()(const HelpText& h) const {
    out << h.text << "\n";
    return 0;
  }
  int operator()(const UsageError& e) const {
    log << "experiment: " << e.message << "\n" << e.usage << "\n";
    return 2;
  }
};

}  // namespace

void requirePrograms(const GameSettings& game) {
  requireProgram(game.server, "server");
  requireProgram(game.player, "player");
  if (!game.profile.empty()) requireProfile(game.profile);
  if (!game.era.empty()) eraArguments(game.era);  // a bad era file fails here, before any game
}

int runCommand(const Command& command, std::ostream& out, std::ostream& log) {
  return runCommand(command, out, log, requirePrograms);
}

int runCommand(const Command& command, std::ostream& out, std::ostream& log, const ProgramCheck& check_programs) {
  try {
    return std::visit(Dispatch{out, log, check_programs}, command);
  } catch (const GameInterrupted&) {
    log << "experiment: interrupted; every game process was stopped. Run the same command again to continue.\n";
    return 130;
  } catch (const std::exception& e) {
    log << "experiment: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace pg::experiment
