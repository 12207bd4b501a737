// The policies command: the policy map, each policy greedy against the random-pass team on the same
// seeds, the whole of it or one --part of it as the jobs of `experiment submit` run it.
#include <algorithm>
#include <stdexcept>

#include "experiment/cli/command_parsers.h"
#include "experiment/cli/common_options.h"
#include "experiment/cli/option_checks.h"

namespace pg::experiment::cli {
namespace po = boost::program_options;
namespace {

// The policies options that are not bound straight into its command.
struct PoliciesOptionValues {
  std::string out, part;
  int task = 0;
  std::vector<std::string> policies, from;
  double temperature = 0.0;
};

void addPoliciesOptions(po::options_description& d, PoliciesCommand& c, PoliciesOptionValues& v) {
  d.add_options()("help", "print this help")("out", po::value(&v.out)->required(), "folder of the map, e.g. runs/map")
      ("policy", po::value(&v.policies)->composing(),
       "NAME=w1,w2,w3,w4,w5, the same w for all four midfielders (repeat it; given, it replaces the default "
       "set: u1..u5, neg_u1..neg_u5, ones, random)")
      ("from", po::value(&v.from)->composing(), "a learned checkpoint, RUN/checkpoints/N or NAME=RUN/checkpoints/N "
                                                "(repeat it)")
      ("games", po::value(&c.games)->default_value(30), "games per policy (the same seeds for every policy)")
      ("jobs", po::value(&c.jobs)->default_value(defaultTable1Jobs()), "games played at the same time (default 2, "
                                                                       "1 on a one-core machine)")
      ("seed", po::value(&c.seed)->default_value(1), "base seed (game k gets seed + 100000 + k, for every policy)")
      ("temperature", po::value(&v.temperature), "greedy temperature (default: the player's, 0.01)")
      ("part", po::value(&v.part), "one piece only, as the jobs of `experiment submit` run it: evaluation (one game, "
                                   "in policies/NAME/tasks/) or report (collects the tasks; fails naming what is "
                                   "missing, else writes policies.md and policies.csv)")
      ("eval-policy", po::value(&c.part_policy), "--part evaluation: the policy's name ...")
      ("eval-game", po::value(&c.part_game), "... and the game")
      ("eval-task", po::value(&v.task), "--part evaluation: the task of submit's job array instead, "
                                        "(P - 1) * games + K for game K of the P-th policy (random is the first)");
}

// The --policy and --from policies in policySet()'s order (the default set when none is given).
std::vector<PolicySpec> policiesOf(const PoliciesOptionValues& v) {
  try {
    std::vector<PolicySpec> given, checkpoints;
    for (const auto& text : v.policies) given.push_back(parsePolicyOption(text));
    for (const auto& text : v.from) checkpoints.push_back(parseFromOption(text));
    return policySet(std::move(given), std::move(checkpoints));
  } catch (const std::invalid_argument& e) {
    throw ParseFailure{e.what()};
  }
}

PoliciesPart policiesPartOf(const std::string& part) {
  if (part == "evaluation") return PoliciesPart::Evaluation;
  if (part == "report") return PoliciesPart::Report;
  if (!part.empty()) throw ParseFailure{"--part must be evaluation or report"};
  return PoliciesPart::Whole;
}

// --part evaluation names one game of one policy, by name and game or by the task of submit's job
// array; no other part takes a game.
void bindEvaluationPart(PoliciesCommand& c, const PoliciesOptionValues& v, const po::variables_map& vm) {
  const bool by_name = vm.count("eval-policy") || vm.count("eval-game");
  if (c.part != PoliciesPart::Evaluation) {
    if (by_name || vm.count("eval-task")) throw ParseFailure{"--eval-policy, --eval-game and --eval-task go with --part evaluation"};
  } else if (vm.count("eval-task")) {
    if (by_name) throw ParseFailure{"--eval-task stands for --eval-policy and --eval-game: give one or the other"};
    const int tasks = static_cast<int>(c.policies.size()) * c.games;
    if (v.task < 1 || v.task > tasks) throw ParseFailure{"--eval-task must lie in 1.." + std::to_string(tasks)};
    c.part_policy = c.policies[static_cast<std::size_t>((v.task - 1) / c.games)].name;
    c.part_game = (v.task - 1) % c.games + 1;
  } else {
    if (!vm.count("eval-policy") || !vm.count("eval-game"))
      throw ParseFailure{"--part evaluation needs --eval-policy NAME and --eval-game K (or --eval-task T)"};
    if (std::none_of(c.policies.begin(), c.policies.end(), [&](const PolicySpec& p) { return p.name == c.part_policy; }))
      throw ParseFailure{"--eval-policy must name one of the map's policies"};
    requireGameWithin(c.part_game, c.games, "--games");
  }
}

}  // namespace

Command parsePolicies(const std::vector<std::string>& args, const InstallPaths& install) {
  GameOptionValues game;
  PoliciesCommand c;
  PoliciesOptionValues v;
  po::options_description d("policies options");
  addPoliciesOptions(d, c, v);
  addGameOptions(d, game);
  if (asksForHelp(args)) return HelpText{helpOf("policies", d)};
  const auto vm = parseOptions(args, d);
  c.game = toSettings(game, install);
  c.out = absolutePath(v.out);
  requirePositive(c.games, "--games");
  requirePositive(c.jobs, "--jobs");
  c.temperature = positiveIfGiven(v.temperature, "--temperature");
  c.policies = policiesOf(v);
  c.part = policiesPartOf(v.part);
  bindEvaluationPart(c, v, vm);
  return c;
}

}  // namespace pg::experiment::cli
