#include "experiment/report/run_report.h"

#include <array>
#include <cstdio>
#include <map>
#include <optional>
#include <sstream>

#include "experiment/report/choice_rewards.h"
#include "experiment/report/figures.h"
#include "experiment/report/policy_behaviour.h"
#include "experiment/report/replay_links.h"
#include "experiment/report/table1.h"
#include "experiment/results/results_file.h"
#include "experiment/series/evaluation_series.h"
#include "experiment/series/learning_series.h"
#include "experiment/util/files.h"

namespace pg::experiment {
namespace fs = std::filesystem;

fs::path evaluationFolder(const fs::path& run, int n) { return run / "eval" / std::to_string(n); }

namespace {

// w1..w5 from a weights file's "weights ..." line (the format of src/learning/weights_store).
std::optional<std::array<double, 5>> readWeightsLine(const fs::path& file) {
  std::istringstream in(readTextFile(file));
  for (std::string line; std::getline(in, line);) {
    std::istringstream words(line);
    std::string key;
    words >> key;
    if (key != "weights") continue;
    std::array<double, 5> w{};
    for (double& v : w)
      if (!(words >> v)) return std::nullopt;
    return w;
  }
  return std::nullopt;
}

std::string checkpointWeightsMarkdown(const fs::path& run, const std::vector<int>& checkpoints) {
  std::ostringstream md;
  md << "| N | midfielder | w1 | w2 | w3 | w4 | w5 |\n|---|---|---|---|---|---|---|\n";
  int rows = 0;
  for (const int n : checkpoints) {
    for (int unum = 6; unum <= 9; ++unum) {
      const auto w = readWeightsLine(LearningLayout(run).checkpoint(n) / ("midfielder_" + std::to_string(unum) + ".weights"));
      if (!w) continue;
      md << "| " << n << " | " << unum;
      for (double v : *w) {
        char text[32];
        std::snprintf(text, sizeof text, "%.4f", v);
        md << " | " << text;
      }
      md << " |\n";
      ++rows;
    }
  }
  return rows > 0 ? md.str() : "No checkpoint weights yet.\n";
}

// "profile PATH fnv1a64:HEX" of learn_settings.txt, as "NAME (PATH)".
std::string profileOfRun(const fs::path& run) {
  std::istringstream in(readTextFile(run / "learn_settings.txt"));
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("profile ", 0) != 0) continue;
    std::istringstream words(line.substr(8));
    std::string path;
    words >> path;
    return path == "default" ? "the player's default (conf/player.conf)" : fs::path(path).stem().string() + " (" + path + ")";
  }
  return "not recorded";
}

// "era NAME fnv1a64:HEX" of learn_settings.txt, as the sentence of the report.
std::string eraOfRun(const fs::path& run) {
  std::istringstream in(readTextFile(run / "learn_settings.txt"));
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("era ", 0) != 0) continue;
    std::istringstream words(line.substr(4));
    std::string name;
    words >> name;
    return name + " (conf/server/" + name + ".conf's parameters on top of the server's defaults)";
  }
  return "the server's own defaults (no era recorded)";
}

}  // namespace

std::vector<fs::path> writeRunReport(const fs::path& run, const std::vector<int>& checkpoints, std::ostream& log) {
  std::map<int, std::vector<GameRecord>> by_n;
  std::map<int, PolicyBehaviour> behaviour_by_n;
  std::vector<std::string> notes;
  for (const int n : checkpoints) {
    behaviour_by_n[n] = summarizeDecisions(evaluationFolder(run, n));
    const fs::path csv = evaluationResults(evaluationFolder(run, n));
    const auto loaded = loadResults(csv, evaluationCsvHeader());
    if (loaded.records.empty()) notes.push_back("no evaluation games yet for N = " + std::to_string(n));
    by_n[n] = loaded.records;
  }
  const auto rows = buildTable1(by_n);
  if (const auto it = by_n.find(0); it != by_n.end() && !it->second.empty()) {
    const SeriesSummary reference = summarize(it->second);
    if (reference.wins == 0 || reference.wins == reference.games)
      notes.push_back("the N = 0 win rate is " + std::to_string(reference.wins) + "/" + std::to_string(reference.games) +
                      ", so no p-value is given (a rate of 0 or 1 admits no test)");
  }
  const auto learned = loadResults(LearningLayout(run).results(), learningCsvHeader());

  std::vector<fs::path> written;
  const fs::path fig2 = run / "fig2.png";
  const fs::path fig3 = run / "fig3.png";
  const FigureResult figures = drawLearningFigures(LearningLayout(run).episodes(), run / "figures", fig2, fig3);
  notes.insert(notes.end(), figures.notes.begin(), figures.notes.end());
  const BehaviourFigure behaviour = drawLearningBehaviour(run, run / "figures", run / "learning_behaviour.png");
  notes.insert(notes.end(), behaviour.notes.begin(), behaviour.notes.end());

  std::ostringstream md;
  md << "# Table 1: evaluation after N learning games\n\n"
     << "Learning games played: " << learned.records.size() << " (" << (run / "learn.csv").string() << ").\n"
     << "Base team of both sides: profile " << profileOfRun(run) << ".\n"
     << "Server era: " << eraOfRun(run) << ".\n"
     << "Each row: the team with the weights after N learning games and a low temperature against the random-pass "
        "team (N = 0: random-pass against random-pass), sides alternating. W-D-L and goals are the evaluated "
        "team's. The interval is the 95 % Wilson score interval of the win rate; p is the exact one-sided binomial "
        "probability of at least that many wins if each game were won at our N = 0 win rate.\n\n"
     << table1Markdown(rows) << "\n"
     << "Figures: fig2.png (r50 per midfielder), fig3.png (w1..w5 of midfielder 8); data in figures/.\n\n"
     << replayLinksMarkdown(run, checkpoints)
     << "## The weights at the checkpoints\n\n"
     << checkpointWeightsMarkdown(run, checkpoints) << "\n"
     << "## What the evaluated midfielders chose\n\n"
     << "From the decision logs of the evaluation games (games/eval_NNN/decisions/mf_UNUM.csv): the share of "
        "decisions that were dribbles, of passes that went forward (towards the opponent goal) and to the "
        "goalkeeper, the mean gain in x of a pass (negative: backwards), and the mean probability of the chosen "
        "action (1: deterministic; 1/|A| for uniform random).\n\n"
     << policyBehaviourMarkdown(behaviour_by_n) << "\n"
     << "How these choices changed while learning: learning_behaviour.png (data: figures/learning_behaviour.csv).\n\n"
     << "## Which choices kept the ball while learning\n\n"
     << "Every decision of the learning games with the reward r = -1/L of the possession episode it was made in. "
        "Since r < 0 always, REINFORCE raises w_j when the choices with a higher U_j come with a higher r (a longer "
        "possession), so a positive correlation below means w_j tends to grow.\n\n"
     << choiceRewardsMarkdown(analyseChoiceRewards(run));
  if (!notes.empty()) {
    md << "\nNotes:\n";
    for (const auto& note : notes) md << "- " << note << "\n";
  }
  writeFileAtomically(run / "table1.md", md.str());
  writeFileAtomically(run / "table1.csv", table1Csv(rows));
  written.push_back(run / "table1.md");
  written.push_back(run / "table1.csv");
  written.insert(written.end(), figures.written.begin(), figures.written.end());
  written.insert(written.end(), behaviour.written.begin(), behaviour.written.end());
  for (const auto& note : notes) log << "report: " << note << "\n";
  return written;
}

}  // namespace pg::experiment
