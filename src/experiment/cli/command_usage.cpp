#include "experiment/cli/command_usage.h"

namespace pg::experiment::cli {
namespace {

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
                 "[--games 30] [--jobs J] [--profile P] [--part evaluation|report]"},
    {"ablation", "usage: experiment ablation --out runs/NAME [--profile uva2003] [--against passgrad] "
                 "[--games-learn 10] [--games-eval 30] [--checkpoint 10] [--jobs J]"},
    {"report", "usage: experiment report --out runs/NAME [--checkpoints 0,5,10,30,50] [--seeds 1,2,3]"},
    {"merge", "usage: experiment merge --out FILE [--side-column evaluated_side|learning_side] RESULT.csv..."},
    {"submit", "usage: experiment submit table1|policies [their options] --slurm [--partition P] [--sbatch-arg A]... "
               "[--dry-run]"},
};

}  // namespace

std::string usageOf(const std::string& command) {
  for (const auto& u : kUsages)
    if (command == u.name) return u.line;
  return kProgramUsage;
}

}  // namespace pg::experiment::cli
