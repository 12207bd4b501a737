#include "experiment/report/policy_behaviour.h"

#include <cstdio>
#include <sstream>

#include "experiment/logs/decision_log.h"

namespace pg::experiment {
namespace fs = std::filesystem;
namespace {

constexpr int kGoalkeeperNumber = 1;

void add(PolicyBehaviour& b, const DecisionRow& d) {
  ++b.decisions;
  b.probability_sum += d.probability;
  if (d.dribble) {
    ++b.dribbles;
    return;
  }
  ++b.passes;
  const Vec2 pass = d.target - d.passer;
  if (pass.x() > 0.0) ++b.forward_passes;
  if (d.receiver == kGoalkeeperNumber) ++b.goalkeeper_passes;
  b.advance_sum += pass.x();
  b.length_sum += pass.norm();
}

std::string fixed(double value, int digits) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", digits, value);
  return text;
}

std::string share(long part, long whole) {
  return whole > 0 ? fixed(100.0 * static_cast<double>(part) / static_cast<double>(whole), 0) + " %" : "-";
}
std::string mean(double sum, long count) { return count > 0 ? fixed(sum / static_cast<double>(count), 1) : "-"; }

}  // namespace

PolicyBehaviour summarizeDecisions(const fs::path& eval_dir) {
  PolicyBehaviour b;
  std::error_code error;
  for (const auto& game : fs::directory_iterator(eval_dir / "games", error)) {
    const fs::path decisions = game.path() / "decisions";
    if (!fs::is_directory(decisions, error)) continue;
    bool any = false;
    for (const auto& file : fs::directory_iterator(decisions, error)) {
      if (file.path().extension() != ".csv") continue;
      for (const DecisionRow& d : readDecisionLog(file.path())) add(b, d);
      any = true;
    }
    if (any) ++b.games;
  }
  return b;
}

std::string policyBehaviourMarkdown(const std::map<int, PolicyBehaviour>& by_n) {
  std::ostringstream md;
  md << "| N | games | decisions per game | dribbles | passes forward | passes to the goalkeeper | mean pass advance "
        "[m] | mean pass length [m] | mean pi(chosen) |\n"
     << "|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& [n, b] : by_n) {
    md << "| " << n << " | " << b.games << " | ";
    if (b.decisions == 0) {
      md << "no decision logs | - | - | - | - | - | - |\n";
      continue;
    }
    md << mean(static_cast<double>(b.decisions), b.games) << " | " << share(b.dribbles, b.decisions) << " | "
       << share(b.forward_passes, b.passes) << " | " << share(b.goalkeeper_passes, b.passes) << " | "
       << mean(b.advance_sum, b.passes) << " | " << mean(b.length_sum, b.passes) << " | "
       << fixed(b.probability_sum / static_cast<double>(b.decisions), 2) << " |\n";
  }
  return md.str();
}

}  // namespace pg::experiment
