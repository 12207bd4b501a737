#include "experiment/cli/command_line.h"

#include "experiment/series/profile_file.h"
#include "experiment/series/server_era.h"
#include "learning/reward_rule.h"

#include <unistd.h>

#include <boost/program_options.hpp>
#include <cctype>
#include <sstream>
#include <thread>

namespace pg::experiment {
namespace po = boost::program_options;
namespace fs = std::filesystem;
namespace {

constexpr const char* kUsage =
    "usage: experiment play|learn|evaluate|table1|ablation|policies|report|merge|submit [options]   (experiment "
    "COMMAND --help for details)";

struct CommandUsage {
  const char* name;
  const char* line;
};

constexpr CommandUsage kUsages[] = {
    {"play", "usage: experiment play [--server PATH] [--left NAME] [--right NAME] [--left-policy P] [--right-policy P] "
             "[--seed S] [--half-time SECONDS] [--out DIR] [more options: --help]"},
    {"learn", "usage: experiment learn --games 50 --out runs/NAME [--seed S] [--server PATH] [--checkpoints 5,10,30,50]"},
    {"evaluate", "usage: experiment evaluate --weights DIR|none --games 30 --out DIR [--jobs J] [--seed S]"},
    {"table1", "usage: experiment table1 --out runs/NAME [--games-learn 50] [--games-eval 30] [--jobs J] "
               "[--checkpoints 0,5,10,30,50] [--reward RULE] [--seeds 1,2,3]"},
    {"policies", "usage: experiment policies --out DIR [--policy NAME=w1,w2,w3,w4,w5]... [--from RUN/checkpoints/N]... "
                 "[--games 30] [--jobs J] [--profile P]"},
    {"ablation", "usage: experiment ablation --out runs/NAME [--profile uva2003] [--against passgrad] "
                 "[--games-learn 10] [--games-eval 30] [--checkpoint 10] [--jobs J]"},
    {"report", "usage: experiment report --out runs/NAME [--checkpoints 0,5,10,30,50] [--seeds 1,2,3]"},
    {"merge", "usage: experiment merge --out FILE [--side-column evaluated_side|learning_side] RESULT.csv..."},
    {"submit", "usage: experiment submit table1 [table1 options] --slurm [--partition P] [--sbatch-arg A]... "
               "[--dry-run]"},
};

std::string usageOf(const std::string& command) {
  for (const auto& u : kUsages)
    if (command == u.name) return u.line;
  return kUsage;
}

struct ParseFailure {
  std::string message;
};

fs::path absolute(const std::string& path) { return fs::absolute(fs::path(path)).lexically_normal(); }

// Options every game-playing command has, bound into a GameSettings.
struct GameOptionValues {
  std::string server, player, root;
  double half_time = 0.0;
  long timeout = 0;
  std::vector<std::string> server_args, player_args;
  bool keep_text_logs = false;
  bool no_gzip = false;
  bool html = false;
  int attempts = 2;
  std::string profile = kDefaultProfile;
  std::string era = kDefaultEra;
};

void addGameOptions(po::options_description& d, GameOptionValues& v) {
  d.add_options()
      ("server", po::value(&v.server), "server program (default: soccer_server next to experiment; a path to a "
                                       "real rcssserver works too)")
      ("player", po::value(&v.player), "player program (default: player next to experiment)")
      ("root", po::value(&v.root), "project folder the children run in (conf/ is read there)")
      ("half-time", po::value(&v.half_time), "server::half_time in seconds (default: the server's, 300)")
      ("timeout", po::value(&v.timeout), "wall-clock limit per game in seconds (default: from half_time)")
      ("server-arg", po::value(&v.server_args)->composing(), "extra server argument, e.g. server::coach=false")
      ("player-arg", po::value(&v.player_args)->composing(), "extra argument for every player")
      ("keep-text-logs", po::bool_switch(&v.keep_text_logs), "keep the .rcl of series games")
      ("no-gzip", po::bool_switch(&v.no_gzip), "leave the .rcg of series games uncompressed")
      ("html", po::bool_switch(&v.html), "write game.html, a replay page (scripts/view.sh), beside each series game's log")
      ("attempts", po::value(&v.attempts), "times a failing game is tried (default 2)")
      ("profile", po::value(&v.profile), "base-team profile of both teams: a name in conf/profiles (uva2003, "
                                         "passgrad) or a file (default uva2003, the paper's base team)")
      ("era", po::value(&v.era), "server era: a name in conf/server (rcssserver-13, the paper's time, the default; "
                                 "rcssserver-19, the server's own defaults) or a file; its parameters come before "
                                 "--server-arg");
}

GameSettings toSettings(const GameOptionValues& v, const InstallPaths& install) {
  GameSettings s;
  s.server = v.server.empty() ? install.bin_dir / "soccer_server" : absolute(v.server);
  s.player = v.player.empty() ? install.bin_dir / "player" : absolute(v.player);
  s.working_dir = v.root.empty() ? install.root : absolute(v.root);
  if (v.half_time != 0.0) {
    if (v.half_time < 0.0) throw ParseFailure{"--half-time must be positive"};
    s.half_time = v.half_time;
  }
  if (v.timeout < 0) throw ParseFailure{"--timeout must not be negative"};
  if (v.attempts < 1) throw ParseFailure{"--attempts must be at least 1"};
  s.timeout = std::chrono::seconds(v.timeout);
  s.server_args = v.server_args;
  s.player_args = v.player_args;
  s.keep_text_logs = v.keep_text_logs;
  s.gzip_game_logs = !v.no_gzip;
  s.write_replay_page = v.html;
  s.attempts = v.attempts;
  try {
    s.profile = profilePath(v.profile, s.working_dir);
    s.era = eraPath(v.era, s.working_dir);
  } catch (const std::runtime_error& e) {
    throw ParseFailure{e.what()};
  }
  return s;
}

// The learners' reward rule (learning option `reward`); empty means the player's default.
void requireRewardRule(const std::string& reward) {
  if (reward.empty() || learning::isRewardRule(reward)) return;
  std::string known;
  for (const auto& name : learning::rewardRuleNames()) known += (known.empty() ? "" : ", ") + name;
  throw ParseFailure{"--reward must be one of " + known};
}

constexpr const char* kRewardHelp =
    "reward rule of the learners: inverse_length (the paper's -1/L, the default), remaining_length, territory "
    "or goal (docs/learning-signal.md)";

std::vector<int> checkpointsOrFail(const std::string& text) {
  const auto list = parseCheckpointList(text);
  if (!list || list->empty()) throw ParseFailure{"--checkpoints needs increasing non-negative numbers like 0,5,10"};
  return *list;
}

void requirePositive(int value, const char* option) {
  if (value < 1) throw ParseFailure{std::string(option) + " must be at least 1"};
}

struct TeamOptionValues {
  std::string name, policy, weights, episode_log;
  double temperature = 0.0, learning_rate = -1.0;
};

void addTeamOptions(po::options_description& d, TeamOptionValues& v, const std::string& side, const char* name) {
  d.add_options()
      ((side).c_str(), po::value(&v.name)->default_value(name), "team name")
      ((side + "-policy").c_str(), po::value(&v.policy)->default_value("random"), "learn, greedy or random")
      ((side + "-weights").c_str(), po::value(&v.weights), "weights folder (learn: default OUT/weights_SIDE)")
      ((side + "-temperature").c_str(), po::value(&v.temperature), "Boltzmann T while learning")
      ((side + "-learning-rate").c_str(), po::value(&v.learning_rate), "learning rate epsilon")
      ((side + "-episode-log").c_str(), po::value(&v.episode_log),
       "episode CSV, {unum} replaced (learn: default OUT/episodes_SIDE/mf_{unum}.csv)");
}

TeamSetup toTeam(const TeamOptionValues& v, const std::string& side, const fs::path& out) {
  if (!validTeamName(v.name)) throw ParseFailure{"--" + side + " must be 1-15 letters, digits, '-' or '_'"};
  if (v.policy != "learn" && v.policy != "greedy" && v.policy != "random")
    throw ParseFailure{"--" + side + "-policy must be learn, greedy or random"};
  TeamSetup t;
  t.name = v.name;
  t.policy = v.policy;
  if (!v.weights.empty()) t.weights = absolute(v.weights);
  if (v.policy == "learn" && !t.weights) t.weights = out / ("weights_" + side);
  if (v.policy == "greedy" && !t.weights) throw ParseFailure{"--" + side + "-policy greedy needs --" + side + "-weights"};
  if (v.temperature != 0.0) {
    if (v.temperature < 0.0) throw ParseFailure{"--" + side + "-temperature must be positive"};
    t.temperature = v.temperature;
  }
  if (v.learning_rate >= 0.0) t.learning_rate = v.learning_rate;
  if (!v.episode_log.empty())
    t.episode_log = v.episode_log == "none" ? v.episode_log : absolute(v.episode_log).string();
  else
    t.episode_log = v.policy == "learn" ? (out / ("episodes_" + side) / "mf_{unum}.csv").string() : "none";
  return t;
}

po::variables_map parse(const std::vector<std::string>& args, const po::options_description& d,
                        const po::positional_options_description* positional = nullptr) {
  po::variables_map vm;
  po::command_line_parser parser(args);
  parser.options(d);
  if (positional) parser.positional(*positional);
  po::store(parser.run(), vm);
  po::notify(vm);
  return vm;
}

std::string helpOf(const std::string& command, const po::options_description& d) {
  std::ostringstream text;
  text << usageOf(command) << "\n\n" << d;
  return text.str();
}

Command parsePlay(const std::vector<std::string>& args, const InstallPaths& install) {
  GameOptionValues game;
  TeamOptionValues left, right;
  std::uint64_t seed = 1;
  std::string out = "runs/play", subject = "left";
  int game_number = 1;
  po::options_description d("play options");
  d.add_options()("help", "print this help")("seed", po::value(&seed), "seed of the server and the players")
      ("out", po::value(&out), "folder of the game's logs and result.csv (default runs/play)")
      ("game", po::value(&game_number), "game index written to result.csv (for merging)")
      ("subject", po::value(&subject), "side written as the subject in result.csv: left or right");
  addTeamOptions(d, left, "left", "PGLeft");
  addTeamOptions(d, right, "right", "PGRight");
  addGameOptions(d, game);
  const auto vm = parse(args, d);
  if (vm.count("help")) return HelpText{helpOf("play", d)};
  PlayCommand c;
  c.game = toSettings(game, install);
  c.out = absolute(out);
  c.left = toTeam(left, "left", c.out);
  c.right = toTeam(right, "right", c.out);
  if (c.left.name == c.right.name) throw ParseFailure{"the two teams need different names"};
  c.seed = seed;
  requirePositive(game_number, "--game");
  c.game_number = game_number;
  const auto side = parseSideName(subject);
  if (!side) throw ParseFailure{"--subject must be left or right"};
  c.subject_side = *side;
  return c;
}

Command parseLearn(const std::vector<std::string>& args, const InstallPaths& install) {
  GameOptionValues game;
  LearnCommand c;
  std::string out, checkpoints = "5,10,30,50";
  int jobs = 1;
  po::options_description d("learn options");
  d.add_options()("help", "print this help")("games", po::value(&c.games)->default_value(50), "learning games")
      ("out", po::value(&out)->required(), "run folder, e.g. runs/NAME")
      ("seed", po::value(&c.seed)->default_value(1), "base seed (game k gets seed + k)")
      ("checkpoints", po::value(&checkpoints),
       "games after which the weights are kept (default 5,10,30,50 up to --games, and --games)")
      ("temperature", po::value(&c.temperature)->default_value(10.0), "T while learning")
      ("learning-rate", po::value(&c.learning_rate)->default_value(0.1), "epsilon")
      ("reward-baseline", po::value(&c.reward_baseline), "REINFORCE baseline of the learners: none (the paper's "
                                                         "rule) or running_mean (default: conf/learning.conf)")
      ("reward", po::value(&c.reward), kRewardHelp)
      ("jobs", po::value(&jobs), "ignored: learning games run one after another");
  addGameOptions(d, game);
  if (std::find(args.begin(), args.end(), "--help") != args.end()) return HelpText{helpOf("learn", d)};
  const auto vm = parse(args, d);
  c.game = toSettings(game, install);
  c.out = absolute(out);
  c.jobs_given = vm.count("jobs") > 0;
  requirePositive(c.games, "--games");
  if (vm.count("checkpoints")) {
    c.checkpoints = checkpointsOrFail(checkpoints);
    if (c.checkpoints.back() > c.games)
      throw ParseFailure{"--checkpoints must not exceed --games (" + std::to_string(c.games) + ")"};
  } else {
    // The paper's 5, 10, 30, 50 as far as the run goes, and always the last game.
    c.checkpoints.clear();
    for (const int n : {5, 10, 30, 50})
      if (n < c.games) c.checkpoints.push_back(n);
    c.checkpoints.push_back(c.games);
  }
  if (c.temperature <= 0.0) throw ParseFailure{"--temperature must be positive"};
  if (c.learning_rate < 0.0) throw ParseFailure{"--learning-rate must not be negative"};
  if (!c.reward_baseline.empty() && !validRewardBaseline(c.reward_baseline))
    throw ParseFailure{"--reward-baseline must be none or running_mean"};
  requireRewardRule(c.reward);
  return c;
}

Command parseEvaluate(const std::vector<std::string>& args, const InstallPaths& install) {
  GameOptionValues game;
  EvaluateCommand c;
  std::string out, weights;
  double temperature = 0.0;
  po::options_description d("evaluate options");
  d.add_options()("help", "print this help")
      ("weights", po::value(&weights)->required(), "weights folder of the evaluated team, or 'none' (random passes)")
      ("games", po::value(&c.games)->default_value(30), "evaluation games")
      ("out", po::value(&out)->required(), "folder of eval.csv and the games")
      ("jobs", po::value(&c.jobs)->default_value(1), "games played at the same time")
      ("seed", po::value(&c.seed)->default_value(1), "base seed (game k gets seed + 100000 + k)")
      ("temperature", po::value(&temperature), "greedy temperature (default: the player's, 0.01)");
  addGameOptions(d, game);
  if (std::find(args.begin(), args.end(), "--help") != args.end()) return HelpText{helpOf("evaluate", d)};
  parse(args, d);
  c.game = toSettings(game, install);
  c.out = absolute(out);
  if (weights != "none") c.weights = absolute(weights);
  if (temperature < 0.0) throw ParseFailure{"--temperature must be positive"};
  if (temperature > 0.0) c.temperature = temperature;
  requirePositive(c.games, "--games");
  requirePositive(c.jobs, "--jobs");
  return c;
}

// Two games at a time: the evaluations beside the learning games made a table1 1.2 times shorter on
// two cores (2026-12-17, the same results); one core gains nothing from it.
int defaultTable1Jobs() { return std::thread::hardware_concurrency() >= 2 ? 2 : 1; }

Command parseTable1(const std::vector<std::string>& args, const InstallPaths& install) {
  GameOptionValues game;
  Table1Command c;
  std::string out, checkpoints = "0,5,10,30,50", part, seeds;
  double temperature = 0.0;
  po::options_description d("table1 options");
  d.add_options()("help", "print this help")("out", po::value(&out)->required(), "run folder, e.g. runs/NAME")
      ("games-learn", po::value(&c.games_learn)->default_value(50), "learning games")
      ("games-eval", po::value(&c.games_eval)->default_value(30), "evaluation games per checkpoint")
      ("jobs", po::value(&c.jobs)->default_value(defaultTable1Jobs()),
       "games played at the same time; from 2 on the evaluations run beside the learning games "
       "(default 2, 1 on a one-core machine)")
      ("seed", po::value(&c.seed)->default_value(1), "base seed")
      ("checkpoints", po::value(&checkpoints), "N values to evaluate (default 0,5,10,30,50)")
      ("eval-temperature", po::value(&temperature), "greedy temperature (default: the player's, 0.01)")
      ("reward-baseline", po::value(&c.reward_baseline), "REINFORCE baseline of the learners: none or running_mean")
      ("part", po::value(&part), "one piece only, as the jobs of `experiment submit` run it: learning, evaluation "
                                 "(game --eval-game of N = --eval-n, in eval/N/tasks/) or report (collects the "
                                 "evaluation tasks; fails naming what is missing, else writes the report)")
      ("eval-n", po::value(&c.part_n), "--part evaluation: the checkpoint N")
      ("eval-game", po::value(&c.part_game), "--part evaluation: the game")
      ("reward", po::value(&c.reward), kRewardHelp)
      ("seeds", po::value(&seeds), "independent learning runs, e.g. 1,2,3: one table1 per seed in OUT/seed_S "
                                   "and a combined table (seeds.md, seeds.csv, fig3_seeds.png); replaces --seed");
  addGameOptions(d, game);
  if (std::find(args.begin(), args.end(), "--help") != args.end()) return HelpText{helpOf("table1", d)};
  const auto vm = parse(args, d);
  c.game = toSettings(game, install);
  c.out = absolute(out);
  c.checkpoints = checkpointsOrFail(checkpoints);
  requirePositive(c.games_learn, "--games-learn");
  requirePositive(c.games_eval, "--games-eval");
  requirePositive(c.jobs, "--jobs");
  if (c.checkpoints.back() > c.games_learn)
    throw ParseFailure{"--checkpoints must not exceed --games-learn (" + std::to_string(c.games_learn) + ")"};
  if (temperature < 0.0) throw ParseFailure{"--eval-temperature must be positive"};
  if (temperature > 0.0) c.eval_temperature = temperature;
  if (!c.reward_baseline.empty() && !validRewardBaseline(c.reward_baseline))
    throw ParseFailure{"--reward-baseline must be none or running_mean"};
  requireRewardRule(c.reward);
  if (vm.count("seeds")) {
    const auto list = parseSeedList(seeds);
    if (!list) throw ParseFailure{"--seeds needs distinct positive numbers like 1,2,3"};
    if (!vm["seed"].defaulted()) throw ParseFailure{"--seeds replaces --seed: give one of them"};
    c.seeds = *list;
  }
  if (part == "learning") c.part = Table1Part::Learning;
  else if (part == "evaluation") c.part = Table1Part::Evaluation;
  else if (part == "report") c.part = Table1Part::Report;
  else if (!part.empty()) throw ParseFailure{"--part must be learning, evaluation or report"};
  if (c.part == Table1Part::Evaluation) {
    if (!vm.count("eval-n") || !vm.count("eval-game"))
      throw ParseFailure{"--part evaluation needs --eval-n N and --eval-game K"};
    if (std::find(c.checkpoints.begin(), c.checkpoints.end(), c.part_n) == c.checkpoints.end())
      throw ParseFailure{"--eval-n must be one of --checkpoints"};
    if (c.part_game < 1 || c.part_game > c.games_eval) throw ParseFailure{"--eval-game must lie in 1..--games-eval"};
  } else if (vm.count("eval-n") || vm.count("eval-game")) {
    throw ParseFailure{"--eval-n and --eval-game go with --part evaluation"};
  }
  if (!c.seeds.empty() && c.part != Table1Part::Whole) throw ParseFailure{"--seeds and --part go separately: a part is one seed's"};
  return c;
}

// `submit EXPERIMENT [its options] --slurm [--partition P] [--sbatch-arg A]... [--dry-run]`: the submit
// options are taken out wherever they stand, the rest is the experiment's own command line.
Command parseSubmit(const std::vector<std::string>& args, const InstallPaths& install) {
  if (args.empty() || args.front() == "--help" || args.front() == "-h")
    return HelpText{usageOf("submit") + "\n\n"
                    "Submits the experiment as Slurm jobs and returns: one learning job, one evaluation job array per\n"
                    "checkpoint (a game per task; N > 0 after the learning job succeeded), and a report job after all\n"
                    "of them, which writes table1.md / table1.csv and the figures, or fails naming what is missing.\n"
                    "Submitted again, it submits only what is missing. The jobs, scripts and logs: RUN/slurm/.\n\n"
                    "  --slurm             submit to Slurm (sbatch and squeue from PATH; the only scheduler so far)\n"
                    "  --partition P       the partition of every job\n"
                    "  --sbatch-arg A      one more sbatch option for every job, e.g. --sbatch-arg=--time=02:00:00\n"
                    "  --dry-run           write the job scripts and print the sbatch calls, submit nothing\n"};
  const std::string experiment = args.front();
  if (experiment != "table1")
    throw ParseFailure{"submit takes table1 (policies and seeds come with their own commands)"};
  SubmitCommand c;
  bool slurm = false;
  const auto value = [&](std::size_t& i, const std::string& option) -> std::string {
    const std::string& arg = args[i];
    if (arg.size() > option.size() && arg.compare(0, option.size() + 1, option + "=") == 0)
      return arg.substr(option.size() + 1);
    if (i + 1 >= args.size()) throw ParseFailure{option + " needs a value"};
    return args[++i];
  };
  const auto is = [](const std::string& arg, const std::string& option) {
    return arg == option || arg.rfind(option + "=", 0) == 0;
  };
  for (std::size_t i = 1; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (arg == "--slurm") slurm = true;
    else if (arg == "--dry-run") c.slurm.dry_run = true;
    else if (is(arg, "--partition")) c.slurm.partition = value(i, "--partition");
    else if (is(arg, "--sbatch-arg")) c.slurm.sbatch_args.push_back(value(i, "--sbatch-arg"));
    else if (is(arg, "--part") || is(arg, "--eval-n") || is(arg, "--eval-game"))
      throw ParseFailure{arg + " is for the jobs that submit makes, not for submit"};
    else c.table1_args.push_back(arg);
  }
  if (!slurm) throw ParseFailure{"submit needs --slurm (the only scheduler so far)"};
  Command parsed = parseTable1(c.table1_args, install);
  if (auto* help = std::get_if<HelpText>(&parsed)) return *help;
  c.table1 = std::get<Table1Command>(parsed);
  if (!c.table1.seeds.empty()) throw ParseFailure{"submit takes one seed (--seed) for now; submit each seed's table1 into OUT/seed_S"};
  c.program = install.bin_dir / "experiment";
  c.working_dir = fs::current_path();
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
  if (std::find(args.begin(), args.end(), "--help") != args.end()) return HelpText{helpOf("ablation", d)};
  parse(args, d);
  c.game = toSettings(game, install);
  c.profile_name = fs::path(game.profile).stem().string();
  try {
    c.other_profile = profilePath(against, c.game.working_dir);
  } catch (const std::runtime_error& e) {
    throw ParseFailure{e.what()};
  }
  c.other_name = c.other_profile.stem().string();
  if (c.other_profile == c.game.profile) throw ParseFailure{"--against must name another profile than --profile"};
  c.out = absolute(out);
  requirePositive(c.games_learn, "--games-learn");
  requirePositive(c.games_eval, "--games-eval");
  requirePositive(c.checkpoint, "--checkpoint");
  requirePositive(c.jobs, "--jobs");
  if (c.checkpoint > c.games_learn) throw ParseFailure{"--checkpoint must not exceed --games-learn"};
  requireRewardRule(c.reward);
  return c;
}

Command parsePolicies(const std::vector<std::string>& args, const InstallPaths& install) {
  GameOptionValues game;
  PoliciesCommand c;
  std::string out;
  std::vector<std::string> policies, from;
  double temperature = 0.0;
  po::options_description d("policies options");
  d.add_options()("help", "print this help")("out", po::value(&out)->required(), "folder of the map, e.g. runs/map")
      ("policy", po::value(&policies)->composing(),
       "NAME=w1,w2,w3,w4,w5, the same w for all four midfielders (repeat it; given, it replaces the default "
       "set: u1..u5, neg_u1..neg_u5, ones, random)")
      ("from", po::value(&from)->composing(), "a learned checkpoint, RUN/checkpoints/N or NAME=RUN/checkpoints/N "
                                              "(repeat it)")
      ("games", po::value(&c.games)->default_value(30), "games per policy (the same seeds for every policy)")
      ("jobs", po::value(&c.jobs)->default_value(defaultTable1Jobs()), "games played at the same time (default 2, "
                                                                       "1 on a one-core machine)")
      ("seed", po::value(&c.seed)->default_value(1), "base seed (game k gets seed + 100000 + k, for every policy)")
      ("temperature", po::value(&temperature), "greedy temperature (default: the player's, 0.01)");
  addGameOptions(d, game);
  if (std::find(args.begin(), args.end(), "--help") != args.end()) return HelpText{helpOf("policies", d)};
  parse(args, d);
  c.game = toSettings(game, install);
  c.out = absolute(out);
  requirePositive(c.games, "--games");
  requirePositive(c.jobs, "--jobs");
  if (temperature < 0.0) throw ParseFailure{"--temperature must be positive"};
  if (temperature > 0.0) c.temperature = temperature;
  try {
    std::vector<PolicySpec> given, checkpoints;
    for (const auto& text : policies) given.push_back(parsePolicyOption(text));
    for (const auto& text : from) checkpoints.push_back(parseFromOption(text));
    c.policies = policySet(std::move(given), std::move(checkpoints));
  } catch (const std::invalid_argument& e) {
    throw ParseFailure{e.what()};
  }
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
  if (std::find(args.begin(), args.end(), "--help") != args.end()) return HelpText{helpOf("report", d)};
  const auto vm = parse(args, d);
  c.out = absolute(out);
  c.checkpoints = checkpointsOrFail(checkpoints);
  if (vm.count("seeds")) {
    const auto list = parseSeedList(seeds);
    if (!list) throw ParseFailure{"--seeds needs distinct positive numbers like 1,2,3"};
    c.seeds = *list;
  }
  return c;
}

Command parseMerge(const std::vector<std::string>& args) {
  MergeCommand c;
  std::string out;
  std::vector<std::string> inputs;
  po::options_description d("merge options");
  d.add_options()("help", "print this help")("out", po::value(&out)->required(), "merged CSV")
      ("side-column", po::value(&c.side_column)->default_value("evaluated_side"),
       "header name of the subject column (evaluated_side for eval.csv, learning_side for learn.csv)")
      ("input", po::value(&inputs), "result CSVs");
  po::positional_options_description positional;
  positional.add("input", -1);
  if (std::find(args.begin(), args.end(), "--help") != args.end()) return HelpText{helpOf("merge", d)};
  parse(args, d, &positional);
  if (inputs.empty()) throw ParseFailure{"merge needs at least one input CSV"};
  if (c.side_column != "evaluated_side" && c.side_column != "learning_side")
    throw ParseFailure{"--side-column must be evaluated_side or learning_side"};
  c.out = absolute(out);
  for (const auto& input : inputs) c.inputs.push_back(absolute(input));
  return c;
}

}  // namespace

InstallPaths locateInstall() {
  InstallPaths paths;
  std::error_code error;
  const fs::path exe = fs::read_symlink("/proc/self/exe", error);
  paths.bin_dir = error ? fs::current_path() : exe.parent_path();
  // build/bin/experiment -> the project root two levels up, recognised by its conf/ folder.
  const fs::path guess = paths.bin_dir.parent_path().parent_path();
  paths.root = fs::is_directory(guess / "conf") ? guess : fs::current_path();
  return paths;
}

std::optional<std::vector<int>> parseCheckpointList(const std::string& text) {
  std::vector<int> values;
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t comma = text.find(',', start);
    if (comma == std::string::npos) comma = text.size();
    const std::string item = text.substr(start, comma - start);
    if (item.empty() || item.size() > 6 || !std::all_of(item.begin(), item.end(), [](unsigned char ch) {
          return std::isdigit(ch);
        }))
      return std::nullopt;
    const int value = std::stoi(item);
    if (!values.empty() && value <= values.back()) return std::nullopt;
    values.push_back(value);
    start = comma + 1;
  }
  return values;
}

std::optional<std::vector<int>> parseSeedList(const std::string& text) {
  std::vector<int> values;
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t comma = text.find(',', start);
    if (comma == std::string::npos) comma = text.size();
    const std::string item = text.substr(start, comma - start);
    if (item.empty() || item.size() > 6 ||
        !std::all_of(item.begin(), item.end(), [](unsigned char ch) { return std::isdigit(ch); }))
      return std::nullopt;
    const int value = std::stoi(item);
    if (value < 1 || std::find(values.begin(), values.end(), value) != values.end()) return std::nullopt;
    values.push_back(value);
    start = comma + 1;
  }
  return values;
}

bool validTeamName(const std::string& name) {
  if (name.empty() || name.size() > 15) return false;
  return std::all_of(name.begin(), name.end(),
                     [](unsigned char ch) { return std::isalnum(ch) || ch == '-' || ch == '_'; });
}

Command parseCommandLine(const std::vector<std::string>& args, const InstallPaths& install) {
  if (args.empty()) return UsageError{"no command given", kUsage};
  const std::string command = args.front();
  const std::vector<std::string> rest(args.begin() + 1, args.end());
  try {
    if (command == "play") return parsePlay(rest, install);
    if (command == "learn") return parseLearn(rest, install);
    if (command == "evaluate") return parseEvaluate(rest, install);
    if (command == "table1") return parseTable1(rest, install);
    if (command == "ablation") return parseAblation(rest, install);
    if (command == "policies") return parsePolicies(rest, install);
    if (command == "report") return parseReport(rest);
    if (command == "merge") return parseMerge(rest);
    if (command == "submit") return parseSubmit(rest, install);
    if (command == "--help" || command == "help" || command == "-h") return HelpText{kUsage};
    return UsageError{"unknown command '" + command + "'", kUsage};
  } catch (const po::error& e) {
    return UsageError{e.what(), usageOf(command)};
  } catch (const ParseFailure& e) {
    return UsageError{e.message, usageOf(command)};
  }
}

}  // namespace pg::experiment
