#include "experiment/ablation/ablation_report.h"

#include <cstdio>
#include <optional>
#include <sstream>

#include "experiment/ablation/ablation_run.h"
#include "experiment/report/choice_rewards.h"
#include "experiment/report/policy_behaviour.h"
#include "experiment/report/run_report.h"
#include "experiment/results/results_file.h"
#include "experiment/series/evaluation_series.h"
#include "experiment/stats/win_statistics.h"
#include "experiment/util/files.h"
#include "experiment/util/number_text.h"

namespace pg::experiment {
namespace fs = std::filesystem;
namespace {

struct VariantResult {
  SeriesSummary n0, n;
  std::optional<PolicyBehaviour> behaviour;  // evaluated midfielders at N
  std::optional<ChoiceRewards> choices;      // learning games
  std::vector<std::string> notes;
};

SeriesSummary evaluationSummary(const fs::path& dir) {
  return summarize(loadResults(evaluationResults(dir), evaluationCsvHeader()).records);
}

VariantResult resultOf(const fs::path& out, const AblationVariant& v, int checkpoint) {
  VariantResult r;
  const fs::path dir = variantFolder(out, v.id);
  r.n0 = evaluationSummary(evaluationFolder(variantFolder(out, v.same_n0_as.value_or(v.id)), 0));
  r.n = evaluationSummary(evaluationFolder(dir, checkpoint));
  try {
    r.behaviour = summarizeDecisions(evaluationFolder(dir, checkpoint));
    r.choices = analyseChoiceRewards(dir);
  } catch (const std::exception& e) {
    r.notes.push_back(v.id + ": " + e.what());
  }
  return r;
}


double meanOf(const RewardGroup& g) { return g.length_sum / static_cast<double>(g.count); }

std::string meanLength(const RewardGroup& g) { return g.count > 0 ? fixed(meanOf(g), 0) : "-"; }

std::string winRate(const SeriesSummary& s) {
  if (s.games == 0) return "-";
  const Interval i = wilsonInterval(s.wins, s.games);
  return fixed(static_cast<double>(s.wins) / s.games, 2) + " [" + fixed(i.low, 2) + ", " + fixed(i.high, 2) + "]";
}

// P(X >= wins at N) if every game were won at the N = 0 rate; none when that rate admits no test.
std::optional<double> gainP(const VariantResult& r) {
  if (r.n.games == 0 || r.n0.games == 0 || r.n0.wins == 0 || r.n0.wins == r.n0.games) return std::nullopt;
  return binomialUpperTail(r.n.wins, r.n.games, static_cast<double>(r.n0.wins) / r.n0.games);
}

std::string cell(const SeriesSummary& s, bool goals) {
  if (s.games == 0) return "-";
  return goals ? formatGoals(s) : formatWdl(s);
}

}  // namespace

std::vector<fs::path> writeAblationReport(const fs::path& out, const std::vector<AblationVariant>& variants,
                                          int checkpoint) {
  std::ostringstream md, csv;
  const std::string n = std::to_string(checkpoint);
  md << "# Ablation: which base-team property decides whether the learned passes win\n\n"
     << "Each variant learns for " << n << " games against its own random-pass team (same profile), then plays "
     << "evaluation series against it: N = 0 (random-pass against random-pass) and N = " << n
     << " (the learned weights, low temperature). W-D-L and goals are the evaluated team's. Win rate at N = " << n
     << " with its 95 % Wilson interval; p: exact one-sided binomial probability of at least that many wins at the "
        "variant's own N = 0 win rate. Pass shares are the evaluated midfielders' at N = "
     << n << "; mean L (cycles of the possession episode) per choice of the learning games.\n\n"
     << "| variant | W-D-L N=0 | goals N=0 | W-D-L N=" << n << " | goals N=" << n << " | win rate N=" << n
     << " [95 % CI] | p of the gain | passes forward | passes to the goalkeeper | mean L: dribble | forward | back "
        "| to the goalkeeper |\n"
     << "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  csv << "variant,description,n0_games,n0_wins,n0_draws,n0_losses,n0_goals_for,n0_goals_against,n_games,n_wins,"
         "n_draws,n_losses,n_goals_for,n_goals_against,win_rate_low,win_rate_high,p_gain,passes,forward_passes,"
         "goalkeeper_passes,mean_l_dribble,mean_l_forward,mean_l_back,mean_l_goalkeeper\n";
  std::vector<std::string> notes;
  for (const AblationVariant& v : variants) {
    const VariantResult r = resultOf(out, v, checkpoint);
    notes.insert(notes.end(), r.notes.begin(), r.notes.end());
    const auto p = gainP(r);
    const PolicyBehaviour b = r.behaviour.value_or(PolicyBehaviour{});
    const ChoiceRewards c = r.choices.value_or(ChoiceRewards{});
    md << "| " << v.id << " | " << cell(r.n0, false) << " | " << cell(r.n0, true) << " | " << cell(r.n, false)
       << " | " << cell(r.n, true) << " | " << winRate(r.n) << " | " << (p ? fixed(*p, 3) : std::string("-"))
       << " | " << percentOf(b.forward_passes, b.passes) << " | " << percentOf(b.goalkeeper_passes, b.passes) << " | "
       << meanLength(c.dribbles) << " | " << meanLength(c.forward_passes) << " | " << meanLength(c.backward_passes)
       << " | " << meanLength(c.goalkeeper_passes) << " |\n";
    const Interval i = wilsonInterval(r.n.wins, r.n.games);
    const auto mean = [](const RewardGroup& g) { return g.count > 0 ? fixed(meanOf(g), 2) : ""; };
    csv << v.id << ",\"" << v.description << "\"," << r.n0.games << ',' << r.n0.wins << ',' << r.n0.draws << ','
        << r.n0.losses << ',' << r.n0.goals_for << ',' << r.n0.goals_against << ',' << r.n.games << ','
        << r.n.wins << ',' << r.n.draws << ',' << r.n.losses << ',' << r.n.goals_for << ',' << r.n.goals_against
        << ',' << fixed(i.low, 4) << ',' << fixed(i.high, 4) << ',' << (p ? fixed(*p, 4) : "") << ',' << b.passes
        << ',' << b.forward_passes << ',' << b.goalkeeper_passes << ',' << mean(c.dribbles) << ','
        << mean(c.forward_passes) << ',' << mean(c.backward_passes) << ',' << mean(c.goalkeeper_passes) << "\n";
  }
  md << "\nVariants:\n\n";
  for (const AblationVariant& v : variants) {
    md << "- `" << v.id << "`: " << v.description;
    if (v.same_n0_as) md << " (its N = 0 games are those of `" << *v.same_n0_as << "`: the same profile and seeds)";
    md << "\n";
  }
  if (!notes.empty()) {
    md << "\nNotes:\n";
    for (const auto& note : notes) md << "- " << note << "\n";
  }
  writeFileAtomically(out / "ablation.md", md.str());
  writeFileAtomically(out / "ablation.csv", csv.str());
  return {out / "ablation.md", out / "ablation.csv"};
}

}  // namespace pg::experiment
