#pragma once
// The experiment program's command line: one subcommand and its options, parsed into plain structs.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "experiment/policies/policy_set.h"
#include "experiment/run/game_runner.h"
#include "experiment/series/evaluation_series.h"
#include "experiment/series/series_settings.h"

namespace pg::experiment {

struct PlayCommand {
  GameSettings game;
  TeamSetup left;
  TeamSetup right;
  std::uint64_t seed = 1;
  std::filesystem::path out;
  int game_number = 1;            // the row's game index in out/result.csv (for merging cluster games)
  Side subject_side = Side::Left; // the row's subject side
};

struct LearnCommand {
  GameSettings game;
  std::filesystem::path out;
  int games = 50;
  std::uint64_t seed = 1;
  std::vector<int> checkpoints = {5, 10, 30, 50};
  double temperature = 10.0;
  double learning_rate = 0.1;
  std::string reward_baseline;  // empty: the player's default
  std::string reward;           // reward rule of the learners (src/learning/reward_rule.h); empty: default
  bool jobs_given = false;
};

struct EvaluateCommand : GreedyPlay {
  std::optional<std::filesystem::path> weights;  // none: random-pass team
  std::filesystem::path out;
};

// One piece of a table1, as a cluster job runs it (experiment submit); Whole: all of it, here.
enum class Table1Part { Whole, Learning, Evaluation, Report };

struct Table1Command {
  GameSettings game;
  std::filesystem::path out;
  int games_learn = 50;
  int games_eval = 30;
  int jobs = 1;
  std::uint64_t seed = 1;
  std::vector<int> checkpoints = {0, 5, 10, 30, 50};
  std::optional<double> eval_temperature;
  std::string reward_baseline;
  Table1Part part = Table1Part::Whole;
  int part_n = 0;     // Evaluation: the checkpoint N ...
  int part_game = 0;  // ... and the game of its series
  std::string reward;
  // --seeds: independent learning runs, one table1 each in OUT/seed_S, and the combined table; empty:
  // the one run of --seed in OUT.
  std::vector<int> seeds;
  // --seeds with a --part: the seed whose part it is (--part-seed S); 0 with --part report: the
  // combined table over every seed.
  int part_seed = 0;
};

// One piece of a policy map, as a cluster job runs it; Whole: all of it, here.
enum class PoliciesPart { Whole, Evaluation, Report };

struct PoliciesCommand : GreedyPlay {
  std::filesystem::path out;
  std::vector<PolicySpec> policies;  // policySet(): the random-pass row first
  PoliciesPart part = PoliciesPart::Whole;
  std::string part_policy;  // Evaluation: the policy ...
  int part_game = 0;        // ... and the game of its series
};

// Task T of the policy map's job array is game K of the P-th policy (policySet() order, from 1):
// T = (P - 1) * games + K.
inline int policyTask(int policy_index, int game, int games) { return (policy_index - 1) * games + game; }

struct AblationCommand {
  GameSettings game;  // game.profile: the profile under study
  std::string profile_name;
  std::filesystem::path other_profile;
  std::string other_name;
  std::filesystem::path out;
  int games_learn = 10;
  int games_eval = 30;
  int checkpoint = 10;
  int jobs = 1;
  std::uint64_t seed = 1;
  std::string reward;  // reward rule of every variant's learners; empty: the default
};

struct ReportCommand {
  std::filesystem::path out;
  std::vector<int> checkpoints = {0, 5, 10, 30, 50};
  std::vector<int> seeds;  // a `table1 --seeds` folder: every seed's report and the combined one
};

struct MergeCommand {
  std::filesystem::path out;
  std::string side_column = "evaluated_side";
  std::vector<std::filesystem::path> inputs;
};

// The scheduler options of `experiment submit`.
struct SlurmOptions {
  std::string partition;                // --partition; empty: the cluster's default
  std::vector<std::string> sbatch_args; // --sbatch-arg, each given to every sbatch call as it is
  bool dry_run = false;                 // write the scripts and print the sbatch calls, submit nothing
};

// `experiment submit table1|policies ... --slurm`: the experiment as a workflow of Slurm jobs.
struct SubmitCommand {
  std::string experiment;                    // "table1" or "policies": which of the two below
  Table1Command table1;
  PoliciesCommand policies;
  std::vector<std::string> experiment_args;  // as given (less the submit options): every job runs them
  SlurmOptions slurm;
  std::filesystem::path program;         // this experiment program: the jobs run it by this path
  std::filesystem::path working_dir;     // the folder submit ran in: the jobs start there
};

struct HelpText {
  std::string text;
};

struct UsageError {
  std::string message;
  std::string usage;
};

using Command = std::variant<PlayCommand, LearnCommand, EvaluateCommand, Table1Command, AblationCommand,
                             PoliciesCommand, ReportCommand, MergeCommand, SubmitCommand, HelpText, UsageError>;

// Where the binaries and conf/ are found when no option says otherwise.
struct InstallPaths {
  std::filesystem::path bin_dir;  // the folder of the experiment executable
  std::filesystem::path root;     // the project root (has conf/), else the current folder
};
InstallPaths locateInstall();

// args excludes argv[0]. Relative paths come back absolute (the children run in the project root).
Command parseCommandLine(const std::vector<std::string>& args, const InstallPaths& install);

// "0,5,10" -> {0, 5, 10}; nullopt unless non-negative and strictly increasing.
std::optional<std::vector<int>> parseCheckpointList(const std::string& text);

// "1,2,3" -> {1, 2, 3}; nullopt unless positive and distinct.
std::optional<std::vector<int>> parseSeedList(const std::string& text);

// 1-15 characters of letters, digits, '-', '_' (what both servers and our player accept).
bool validTeamName(const std::string& name);

}  // namespace pg::experiment
