#include "experiment/cluster/seeds_workflow.h"

#include "experiment/cli/table1_plan.h"
#include "experiment/cluster/table1_workflow.h"

namespace pg::experiment {
namespace fs = std::filesystem;

std::string seedJobPrefix(int seed) { return "seed" + std::to_string(seed) + "-"; }

Workflow seedsWorkflow(const Table1Command& c, const std::vector<std::string>& table1_args) {
  Workflow workflow;
  workflow.name = c.out.filename().string();
  workflow.folder = c.out / "slurm";
  const auto command = [&](std::initializer_list<std::string> part) {
    std::vector<std::string> words{"table1"};
    words.insert(words.end(), table1_args.begin(), table1_args.end());
    words.insert(words.end(), part);
    return words;
  };
  std::vector<std::string> all;
  for (const int seed : c.seeds) {
    const Table1Command one = seedCommand(c, seed);
    std::vector<std::string> seed_args = table1_args;
    seed_args.insert(seed_args.end(), {"--part-seed", std::to_string(seed)});
    const std::string prefix = seedJobPrefix(seed);
    const auto keys = appendTable1Jobs(workflow, table1Plan(one), seed_args, prefix, false);
    all.insert(all.end(), keys.begin(), keys.end());
    if (keys.empty() && fs::exists(one.out / "table1.md")) continue;
    WorkflowJob report;
    report.key = prefix + "report";
    report.description = "the report of seed " + std::to_string(seed) + " in " + one.out.string() +
                         " (table1.md, table1.csv, figures)";
    report.command = command({"--part-seed", std::to_string(seed), "--part", "report"});
    report.after_any = keys;
    workflow.jobs.push_back(report);
    all.push_back(report.key);
  }
  WorkflowJob combined;
  combined.key = "seeds-report";
  combined.description = "the combined table of every seed in " + c.out.string() + " (seeds.md, seeds.csv, fig3_seeds.png)";
  combined.command = command({"--part", "report"});
  combined.after_any = all;
  workflow.jobs.push_back(combined);
  return workflow;
}

}  // namespace pg::experiment
