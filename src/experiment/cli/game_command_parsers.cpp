// The commands that play games or series directly: play (one game), learn, evaluate, and merge, which
// joins the result files of games played apart (play --game/--subject) into one.
#include "experiment/cli/command_parsers.h"
#include "experiment/cli/common_options.h"
#include "experiment/cli/option_checks.h"

namespace pg::experiment::cli {
namespace po = boost::program_options;
namespace fs = std::filesystem;
namespace {

// The options of one team of a play game (--left..., --right...), as given.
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
  if (!v.weights.empty()) t.weights = absolutePath(v.weights);
  if (v.policy == "learn" && !t.weights) t.weights = out / ("weights_" + side);
  if (v.policy == "greedy" && !t.weights) throw ParseFailure{"--" + side + "-policy greedy needs --" + side + "-weights"};
  // Not positiveIfGiven: a NaN temperature is passed on, as it always was.
  if (v.temperature != 0.0) {
    if (v.temperature < 0.0) throw ParseFailure{"--" + side + "-temperature must be positive"};
    t.temperature = v.temperature;
  }
  if (v.learning_rate >= 0.0) t.learning_rate = v.learning_rate;
  if (!v.episode_log.empty())
    t.episode_log = v.episode_log == "none" ? v.episode_log : absolutePath(v.episode_log).string();
  else
    t.episode_log = v.policy == "learn" ? (out / ("episodes_" + side) / "mf_{unum}.csv").string() : "none";
  return t;
}

// Without --checkpoints: the paper's 5, 10, 30, 50 as far as the run goes, and always the last game.
std::vector<int> defaultLearningCheckpoints(int games) {
  std::vector<int> checkpoints;
  for (const int n : {5, 10, 30, 50})
    if (n < games) checkpoints.push_back(n);
  checkpoints.push_back(games);
  return checkpoints;
}

}  // namespace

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
  // Unlike the other commands, play reads --help only once its options parse.
  const auto vm = parseOptions(args, d);
  if (vm.count("help")) return HelpText{helpOf("play", d)};
  PlayCommand c;
  c.game = toSettings(game, install);
  c.out = absolutePath(out);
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
  if (asksForHelp(args)) return HelpText{helpOf("learn", d)};
  const auto vm = parseOptions(args, d);
  c.game = toSettings(game, install);
  c.out = absolutePath(out);
  c.jobs_given = vm.count("jobs") > 0;
  requirePositive(c.games, "--games");
  if (vm.count("checkpoints")) {
    c.checkpoints = checkpointsOrFail(checkpoints);
    requireCheckpointsWithin(c.checkpoints, c.games, "--games");
  } else {
    c.checkpoints = defaultLearningCheckpoints(c.games);
  }
  if (c.temperature <= 0.0) throw ParseFailure{"--temperature must be positive"};
  if (c.learning_rate < 0.0) throw ParseFailure{"--learning-rate must not be negative"};
  requireRewardBaseline(c.reward_baseline);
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
  if (asksForHelp(args)) return HelpText{helpOf("evaluate", d)};
  parseOptions(args, d);
  c.game = toSettings(game, install);
  c.out = absolutePath(out);
  if (weights != "none") c.weights = absolutePath(weights);
  c.temperature = positiveIfGiven(temperature, "--temperature");
  requirePositive(c.games, "--games");
  requirePositive(c.jobs, "--jobs");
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
  if (asksForHelp(args)) return HelpText{helpOf("merge", d)};
  parseOptions(args, d, &positional);
  if (inputs.empty()) throw ParseFailure{"merge needs at least one input CSV"};
  if (c.side_column != "evaluated_side" && c.side_column != "learning_side")
    throw ParseFailure{"--side-column must be evaluated_side or learning_side"};
  c.out = absolutePath(out);
  for (const auto& input : inputs) c.inputs.push_back(absolutePath(input));
  return c;
}

}  // namespace pg::experiment::cli
