#include "experiment/cli/run_commands.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <iostream>

#include "experiment/ablation/ablation_run.h"
#include "experiment/policies/policy_map.h"
#include "experiment/seeds/seed_runs.h"
#include "experiment/seeds/seeds_report.h"
#include "experiment/report/run_report.h"
#include "experiment/results/merge.h"
#include "experiment/series/profile_file.h"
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

void requirePrograms(const GameSettings& game) {
  requireProgram(game.server, "server");
  requireProgram(game.player, "player");
  if (!game.profile.empty()) requireProfile(game.profile);
}

PortAllocator makePorts() { return PortAllocator(defaultFirstPort(), 60000); }

int play(const PlayCommand& c, std::ostream& out, std::ostream& log) {
  requirePrograms(c.game);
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
  spec.extra_server_args = c.game.server_args;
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

int learn(const LearnCommand& c, std::ostream& log) {
  requirePrograms(c.game);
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
  config.out = c.out;
  config.weights = c.weights;
  config.games = c.games;
  config.jobs = c.jobs;
  config.seed = c.seed;
  config.temperature = c.temperature;
  config.game = c.game;
  return config;
}

int evaluate(const EvaluateCommand& c, std::ostream& log) {
  requirePrograms(c.game);
  const RunFolderLock lock(c.out);
  PortAllocator ports = makePorts();
  const auto records = runEvaluation(evaluationConfig(c), ports, log);
  const SeriesSummary s = summarize(records);
  log << "evaluate: " << s.games << " games, evaluated team " << formatWdl(s) << " goals " << formatGoals(s) << "; "
      << evaluationResults(c.out).string() << "\n";
  return 0;
}

// One table1 run in `out` with base seed `seed`: the learning, every N's evaluation, the report.
void table1Run(const Table1Command& c, const fs::path& out, std::uint64_t seed, PortAllocator& ports,
               std::ostream& log, const std::string& heading) {
  std::vector<int> learn_checkpoints;
  std::copy_if(c.checkpoints.begin(), c.checkpoints.end(), std::back_inserter(learn_checkpoints),
               [](int n) { return n > 0; });
  LearningConfig learning = learningConfig(out, c.games_learn, seed, learn_checkpoints, c.game);
  learning.reward_baseline = c.reward_baseline;
  learning.reward = c.reward;
  std::vector<PlannedEvaluation> evaluations;
  for (const int n : c.checkpoints) {
    EvaluateCommand e;
    e.game = c.game;
    if (n > 0) e.weights = LearningLayout(out).checkpoint(n);
    e.out = evaluationFolder(out, n);
    e.games = c.games_eval;
    e.jobs = c.jobs;
    e.seed = seed;
    e.temperature = c.eval_temperature;
    evaluations.push_back({n, evaluationConfig(e)});
  }
  runTable1Games(learning, evaluations, c.jobs, ports, log, heading);
  for (const auto& file : writeRunReport(out, c.checkpoints, log)) log << heading << ": wrote " << file.string() << "\n";
}

int table1(const Table1Command& c, std::ostream& log) {
  requirePrograms(c.game);
  const RunFolderLock lock(c.out);
  PortAllocator ports = makePorts();
  if (c.seeds.empty()) {
    table1Run(c, c.out, c.seed, ports, log, "table1");
    return 0;
  }
  // Independent runs one after another (each already keeps `jobs` games going); the combined table
  // after each, so that it can be read while the next seed learns.
  for (std::size_t k = 0; k < c.seeds.size(); ++k) {
    const int seed = c.seeds[k];
    log << "table1: seed " << seed << " (" << k + 1 << " of " << c.seeds.size() << "), base seed " << seedBase(seed)
        << ", in " << seedFolder(c.out, seed).string() << "\n";
    table1Run(c, seedFolder(c.out, seed), seedBase(seed), ports, log, "table1 seed " + std::to_string(seed));
    writeSeedsReport(c.out, c.seeds, c.checkpoints, log);
  }
  for (const auto& file : writeSeedsReport(c.out, c.seeds, c.checkpoints, log))
    log << "table1: wrote " << file.string() << "\n";
  return 0;
}

int policies(const PoliciesCommand& c, std::ostream& log) {
  requirePrograms(c.game);
  const RunFolderLock lock(c.out);
  PolicyMapConfig config;
  config.out = c.out;
  config.policies = c.policies;
  config.games = c.games;
  config.jobs = c.jobs;
  config.seed = c.seed;
  config.temperature = c.temperature;
  config.game = c.game;
  PortAllocator ports = makePorts();
  for (const auto& file : runPolicyMap(config, ports, log)) log << "policies: wrote " << file.string() << "\n";
  return 0;
}

int ablation(const AblationCommand& c, std::ostream& log) {
  requirePrograms(c.game);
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
  int operator()(const PlayCommand& c) const { return play(c, out, log); }
  int operator()(const LearnCommand& c) const { return learn(c, log); }
  int operator()(const EvaluateCommand& c) const { return evaluate(c, log); }
  int operator()(const Table1Command& c) const { return table1(c, log); }
  int operator()(const AblationCommand& c) const { return ablation(c, log); }
  int operator()(const PoliciesCommand& c) const { return policies(c, log); }
  int operator()(const ReportCommand& c) const { return report(c, log); }
  int operator()(const MergeCommand& c) const { return merge(c, log); }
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

int runCommand(const Command& command, std::ostream& out, std::ostream& log) {
  try {
    return std::visit(Dispatch{out, log}, command);
  } catch (const GameInterrupted&) {
    log << "experiment: interrupted; every game process was stopped. Run the same command again to continue.\n";
    return 130;
  } catch (const std::exception& e) {
    log << "experiment: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace pg::experiment
