#include "experiment/report/policy_behaviour.h"

#include <cstdio>
#include <sstream>

#include "experiment/logs/decision_log.h"
#include "experiment/report/figures.h"
#include "experiment/util/files.h"

#include "experiment/util/number_text.h"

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
  if (pass.x() < 0.0) ++b.backward_passes;
  if (d.receiver == kGoalkeeperNumber) ++b.goalkeeper_passes;
  b.advance_sum += pass.x();
  b.length_sum += pass.norm();
}

std::string mean(double sum, long count) { return count > 0 ? fixed(sum / static_cast<double>(count), 1) : "-"; }

}  // namespace

PolicyBehaviour summarizeGameDecisions(const fs::path& game_dir) {
  PolicyBehaviour b;
  std::error_code error;
  const fs::path decisions = game_dir / "decisions";
  if (!fs::is_directory(decisions, error)) return b;
  for (const auto& file : fs::directory_iterator(decisions, error)) {
    if (file.path().extension() != ".csv") continue;
    for (const DecisionRow& d : readDecisionLog(file.path())) add(b, d);
    b.games = 1;
  }
  return b;
}

PolicyBehaviour summarizeDecisions(const fs::path& eval_dir) {
  PolicyBehaviour total;
  std::error_code error;
  for (const auto& game : fs::directory_iterator(eval_dir / "games", error)) {
    const PolicyBehaviour b = summarizeGameDecisions(game.path());
    total.games += b.games;
    total.decisions += b.decisions;
    total.dribbles += b.dribbles;
    total.passes += b.passes;
    total.forward_passes += b.forward_passes;
    total.backward_passes += b.backward_passes;
    total.goalkeeper_passes += b.goalkeeper_passes;
    total.advance_sum += b.advance_sum;
    total.length_sum += b.length_sum;
    total.probability_sum += b.probability_sum;
  }
  return total;
}

BehaviourFigure drawLearningBehaviour(const fs::path& run, const fs::path& figure_dir, const fs::path& png) {
  BehaviourFigure result;
  // games/learn_001 ... in game order (the folder names sort as the games).
  std::map<std::string, fs::path> games;
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(run / "games", error))
    if (entry.path().filename().string().rfind("learn_", 0) == 0) games[entry.path().filename().string()] = entry.path();
  std::ostringstream csv;
  csv << "game,decisions,dribble_share,forward_pass_share,goalkeeper_pass_share,mean_pass_gain_x\n";
  int rows = 0;
  for (const auto& [name, dir] : games) {
    const PolicyBehaviour b = summarizeGameDecisions(dir);
    if (b.decisions == 0) continue;
    const auto ratio = [](long part, long whole) { return whole > 0 ? static_cast<double>(part) / static_cast<double>(whole) : 0.0; };
    csv << std::stoi(name.substr(6)) << ',' << b.decisions << ',' << fixed(ratio(b.dribbles, b.decisions), 4) << ','
        << fixed(ratio(b.forward_passes, b.passes), 4) << ',' << fixed(ratio(b.goalkeeper_passes, b.passes), 4) << ','
        << (b.passes > 0 ? fixed(b.advance_sum / static_cast<double>(b.passes), 2) : std::string("0")) << '\n';
    ++rows;
  }
  if (rows == 0) {
    result.notes.push_back("no decision logs in the learning games: no learning_behaviour.png");
    return result;
  }
  fs::create_directories(figure_dir);
  const fs::path data = figure_dir / "learning_behaviour.csv";
  writeFileAtomically(data, csv.str());
  result.written.push_back(data);
  const std::string terminal = gnuplotPngTerminal();
  if (terminal.empty()) return result;
  const std::string d = "'" + data.string() + "'";
  const std::string script =
      gnuplotPngHeader(terminal, png) +
      "set title 'Choices of the learning midfielders per learning game'\nset xlabel 'learning game'\n"
      "set ylabel '%'\nset yrange [0:100]\nset key top right\nset grid\nset datafile separator ','\n"
      "plot " + d + " skip 1 using 1:($4*100) with linespoints lw 2 title 'passes forward', " + d +
      " skip 1 using 1:($5*100) with linespoints lw 2 title 'passes to the goalkeeper', " + d +
      " skip 1 using 1:($3*100) with linespoints lw 2 title 'dribbles'\n";
  if (runGnuplotScript(script, figure_dir, "learning_behaviour"))
    result.written.push_back(png);
  else
    result.notes.push_back("gnuplot failed on learning_behaviour.gp, see " + (figure_dir / "gnuplot.log").string());
  return result;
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
    md << mean(static_cast<double>(b.decisions), b.games) << " | " << percentOf(b.dribbles, b.decisions) << " | "
       << percentOf(b.forward_passes, b.passes) << " | " << percentOf(b.goalkeeper_passes, b.passes) << " | "
       << mean(b.advance_sum, b.passes) << " | " << mean(b.length_sum, b.passes) << " | "
       << fixed(b.probability_sum / static_cast<double>(b.decisions), 2) << " |\n";
  }
  return md.str();
}

}  // namespace pg::experiment
