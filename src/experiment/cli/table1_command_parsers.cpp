// The commands of the paper's Table 1 and around it: table1 (learning, then an evaluation per
// checkpoint; with --seeds one run per seed), ablation (table1's learning and evaluation, one base-team
// setting flipped at a time) and report (the tables and figures of a table1 folder again).
#include <algorithm>

#include "experiment/cli/command_parsers.h"
#include "experiment/cli/common_options.h"
#include "experiment/cli/option_checks.h"

namespace pg::experiment::cli {
namespace po = boost::program_options;
namespace fs = std::filesystem;
namespace {

// table1's options that are not bound straight into its command.
struct Table1OptionValues {
  std::string out, checkpoints = "0,5,10,30,50", part, seeds;
  double temperature = 0.0;
};

void addTable1Options(po::options_description& d, Table1Command& c, Table1OptionValues& v) {
  d.add_options()("help", "print this help")("out", po::value(&v.out)->required(), "run folder, e.g. runs/NAME")
      ("games-learn", po::value(&c.games_learn)->default_value(50), "learning games")
      ("games-eval", po::value(&c.games_eval)->default_value(30), "evaluation games per checkpoint")
      ("jobs", po::value(&c.jobs)->default_value(defaultTable1Jobs()),
       "games played at the same time; from 2 on the evaluations run beside the learning games "
       "(default 2, 1 on a one-core machine)")
      ("seed", po::value(&c.seed)->default_value(1), "base seed")
      ("checkpoints", po::value(&v.checkpoints), "N values to evaluate (default 0,5,10,30,50)")
      ("eval-temperature", po::value(&v.temperature), "greedy temperature (default: the player's, 0.01)")
      ("reward-baseline", po::value(&c.reward_baseline), "REINFORCE baseline of the learners: none or running_mean")
      ("part", po::value(&v.part), "one piece only, as the jobs of `experiment submit` run it: learning, evaluation "
                                   "(game --eval-game of N = --eval-n, in eval/N/tasks/) or report (collects the "
                                   "evaluation tasks; fails naming what is missing, else writes the report)")
      ("eval-n", po::value(&c.part_n), "--part evaluation: the checkpoint N")
      ("eval-game", po::value(&c.part_game), "--part evaluation: the game")
      ("reward", po::value(&c.reward), kRewardHelp)
      ("seeds", po::value(&v.seeds), "independent learning runs, e.g. 1,2,3: one table1 per seed in OUT/seed_S "
                                     "and a combined table (seeds.md, seeds.csv, fig3_seeds.png); replaces --seed")
      ("part-seed", po::value(&c.part_seed), "--seeds with --part: the seed whose part it is (--part report "
                                             "without it: the combined table, once every seed is complete)");
}

Table1Part table1PartOf(const std::string& part) {
  if (part == "learning") return Table1Part::Learning;
  if (part == "evaluation") return Table1Part::Evaluation;
  if (part == "report") return Table1Part::Report;
  if (!part.empty()) throw ParseFailure{"--part must be learning, evaluation or report"};
  return Table1Part::Whole;
}

// --part evaluation names one game of one checkpoint's series; no other part takes a game.
void checkEvaluationPart(const Table1Command& c, const po::variables_map& vm) {
  if (c.part == Table1Part::Evaluation) {
    if (!vm.count("eval-n") || !vm.count("eval-game"))
      throw ParseFailure{"--part evaluation needs --eval-n N and --eval-game K"};
    if (std::find(c.checkpoints.begin(), c.checkpoints.end(), c.part_n) == c.checkpoints.end())
      throw ParseFailure{"--eval-n must be one of --checkpoints"};
    requireGameWithin(c.part_game, c.games_eval, "--games-eval");
  } else if (vm.count("eval-n") || vm.count("eval-game")) {
    throw ParseFailure{"--eval-n and --eval-game go with --part evaluation"};
  }
}

// With --seeds, a learning or evaluation part is one seed's; a report part without a seed is the
// combined table.
void checkPartSeed(const Table1Command& c, const po::variables_map& vm) {
  if (vm.count("part-seed")) {
    if (c.seeds.empty() || c.part == Table1Part::Whole) throw ParseFailure{"--part-seed goes with --seeds and --part"};
    if (std::find(c.seeds.begin(), c.seeds.end(), c.part_seed) == c.seeds.end())
      throw ParseFailure{"--part-seed must be one of --seeds"};
  } else if (!c.seeds.empty() && (c.part == Table1Part::Learning || c.part == Table1Part::Evaluation)) {
    throw ParseFailure{"--seeds with --part learning or evaluation needs --part-seed S: a part is one seed's"};
  }
}

}  // namespace

Command parseTable1(const std::vector<std::string>& args, const InstallPaths& install) {
  GameOptionValues game;
  Table1Command c;
  Table1OptionValues v;
  po::options_description d("table1 options");
  addTable1Options(d, c, v);
  addGameOptions(d, game);
  if (asksForHelp(args)) return HelpText{helpOf("table1", d)};
  const auto vm = parseOptions(args, d);
  c.game = toSettings(game, install);
  c.out = absolutePath(v.out);
  c.checkpoints = checkpointsOrFail(v.checkpoints);
  requirePositive(c.games_learn, "--games-learn");
  requirePositive(c.games_eval, "--games-eval");
  requirePositive(c.jobs, "--jobs");
  requireCheckpointsWithin(c.checkpoints, c.games_learn, "--games-learn");
  c.eval_temperature = positiveIfGiven(v.temperature, "--eval-temperature");
  requireRewardBaseline(c.reward_baseline);
  requireRewardRule(c.reward);
  if (vm.count("seeds")) {
    c.seeds = seedsOrFail(v.seeds);
    if (!vm["seed"].defaulted()) throw ParseFailure{"--seeds replaces --seed: give one of them"};
  }
  c.part = table1PartOf(v.part);
  checkEvaluationPart(c, vm);
  checkPartSeed(c, vm);
  return c;
}

Command parseAblation(const std::vector<std::string>& args, const InstallPaths& install) {
  GameOptionValues game;
  AblationCommand c;
  std::string out, against = "passgrad";
  po::options_description d("ablation options");
  d.add_options()("help", "print this help")("out", po::value(&out)->required(), "run folder, e.g. runs/NAME")
      ("against", po::value(&against), "profile whose values the flipped settings take (default passgrad)")
      ("games-learn", po::value(&c.games_learn)->default_value(10), "learning games per variant")
      ("games-eval", po::value(&c.games_eval)->default_value(30), "evaluation games per checkpoint and variant")
      ("checkpoint", po::value(&c.checkpoint)->default_value(10), "N of the evaluation after learning")
      ("jobs", po::value(&c.jobs)->default_value(defaultTable1Jobs()),
       "games played at the same time; from 2 on each variant's N = 0 games run beside its learning "
       "games (default 2, 1 on a one-core machine)")
      ("seed", po::value(&c.seed)->default_value(1), "base seed")
      ("reward", po::value(&c.reward), kRewardHelp);
  addGameOptions(d, game);
  if (asksForHelp(args)) return HelpText{helpOf("ablation", d)};
  parseOptions(args, d);
  c.game = toSettings(game, install);
  c.profile_name = fs::path(game.profile).stem().string();
  // profilePath's own message would name --profile.
  if (against.empty()) throw ParseFailure{"--against must not be empty"};
  c.other_profile = confFileOrFail(profilePath, against, c.game.working_dir);
  c.other_name = c.other_profile.stem().string();
  if (c.other_profile == c.game.profile) throw ParseFailure{"--against must name another profile than --profile"};
  c.out = absolutePath(out);
  requirePositive(c.games_learn, "--games-learn");
  requirePositive(c.games_eval, "--games-eval");
  requirePositive(c.checkpoint, "--checkpoint");
  requirePositive(c.jobs, "--jobs");
  if (c.checkpoint > c.games_learn) throw ParseFailure{"--checkpoint must not exceed --games-learn"};
  requireRewardRule(c.reward);
  return c;
}

Command parseReport(const std::vector<std::string>& args) {
  ReportCommand c;
  std::string out, checkpoints = "0,5,10,30,50", seeds;
  po::options_description d("report options");
  d.add_options()("help", "print this help")("out", po::value(&out)->required(), "run folder")
      ("checkpoints", po::value(&checkpoints), "N values (default 0,5,10,30,50)")
      ("seeds", po::value(&seeds), "the seeds of a table1 --seeds folder: each OUT/seed_S's report and the "
                                   "combined one");
  if (asksForHelp(args)) return HelpText{helpOf("report", d)};
  const auto vm = parseOptions(args, d);
  c.out = absolutePath(out);
  c.checkpoints = checkpointsOrFail(checkpoints);
  if (vm.count("seeds")) c.seeds = seedsOrFail(seeds);
  return c;
}

}  // namespace pg::experiment::cli
