#include "experiment/policies/policy_map_report.h"

#include <map>
#include <sstream>

#include "experiment/logs/episode_log.h"
#include "experiment/policies/policy_map.h"
#include "experiment/results/results_file.h"
#include "experiment/series/evaluation_series.h"
#include "experiment/util/files.h"
#include "experiment/util/number_text.h"

namespace pg::experiment {
namespace fs = std::filesystem;
namespace {

int goalDifference(const GameRecord& r) { return r.goalsFor() - r.goalsAgainst(); }

std::vector<GameRecord> resultsOf(const fs::path& dir) {
  const fs::path csv = evaluationResults(dir);
  if (!fs::exists(csv)) return {};
  return loadResults(csv, evaluationCsvHeader()).records;
}

// Mean L over the episode logs beside the evaluated midfielders' decision logs.
void addEpisodes(const fs::path& dir, PolicyRow& row) {
  double sum = 0.0;
  std::error_code error;
  for (const auto& game : fs::directory_iterator(dir / "games", error)) {
    for (const auto& [unum, file] : findEpisodeLogs(game.path() / "decisions" / "episodes")) {
      for (const EpisodeRow& e : readEpisodeLog(file)) {
        sum += static_cast<double>(e.length);
        ++row.episodes;
      }
    }
  }
  row.mean_length = row.episodes > 0 ? sum / static_cast<double>(row.episodes) : 0.0;
}

std::string share(long part, long whole) { return whole > 0 ? fixed(static_cast<double>(part) / static_cast<double>(whole), 3) : ""; }

// w1..w5 with two decimals; five empty fields when unknown (a --from folder it could not read).
std::string weightsText(const std::optional<PolicyWeights>& w, const char* separator) {
  std::string text;
  for (std::size_t j = 0; j < 5; ++j) text += (j ? separator : "") + (w ? fixed((*w)[j], 2) : std::string());
  return text;
}

}  // namespace

PairedComparison pairedSignTest(const std::vector<GameRecord>& policy, const std::vector<GameRecord>& baseline) {
  std::map<int, const GameRecord*> by_game;
  for (const GameRecord& r : baseline) by_game[r.game] = &r;
  PairedComparison c;
  for (const GameRecord& r : policy) {
    const auto match = by_game.find(r.game);
    // A pair is the same game number with the same seed (and so the same sides); anything else is
    // not paired and left out.
    if (match == by_game.end() || match->second->seed != r.seed) continue;
    ++c.pairs;
    const int d = goalDifference(r) - goalDifference(*match->second);
    if (d > 0) ++c.better;
    else if (d < 0) ++c.worse;
    else ++c.ties;
  }
  if (c.better + c.worse > 0) c.p_value = binomialTwoSided(c.better, c.better + c.worse, 0.5);
  return c;
}

std::vector<PolicyRow> buildPolicyRows(const fs::path& out, const std::vector<PolicySpec>& policies) {
  std::vector<GameRecord> baseline;
  for (const PolicySpec& p : policies)
    if (p.name == kRandomPolicyName) baseline = resultsOf(policyFolder(out, p.name));
  std::vector<PolicyRow> rows;
  for (const PolicySpec& p : policies) {
    const fs::path dir = policyFolder(out, p.name);
    const std::vector<GameRecord> results = resultsOf(dir);
    PolicyRow row;
    row.name = p.name;
    row.description = describePolicy(p);
    row.weights = p.from ? meanWeightsOf(*p.from) : std::optional<PolicyWeights>(p.weights.value_or(PolicyWeights{}));
    row.summary = summarize(results);
    row.win_interval = wilsonInterval(row.summary.wins, row.summary.games);
    if (row.summary.games > 0)
      row.mean_goal_difference =
          static_cast<double>(row.summary.goals_for - row.summary.goals_against) / row.summary.games;
    if (p.name != kRandomPolicyName) row.against_random = pairedSignTest(results, baseline);
    row.behaviour = summarizeDecisions(dir);
    addEpisodes(dir, row);
    rows.push_back(row);
  }
  return rows;
}

std::string policyMapMarkdown(const std::vector<PolicyRow>& rows) {
  std::ostringstream md;
  md << "# Policy map: fixed weights, greedy, against the random-pass team\n\n"
     << "Every policy: all four midfielders with the same w (a --from row: that checkpoint's files, w its mean), "
        "greedy (T = 0.01 unless set), against the random-pass team, on the same game seeds. \"vs random\" "
        "compares the goal difference game by game with the random row's game of the same seed: better-worse-tied "
        "and the two-sided sign test p (ties dropped). Shares are of the evaluated midfielders' decisions "
        "(dribbles) and passes (forward: target x > passer x; back: <; to the goalkeeper: receiver 1, mostly back "
        "passes too). L: the length of our possession episodes as the evaluated midfielders saw them.\n\n"
     << "| policy | w1..w5 | games | W-D-L | goals | win rate [95 % CI] | mean GD | vs random | p | dribbles | "
        "forward | back | to GK | mean L |\n"
     << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const PolicyRow& r : rows) {
    const SeriesSummary& s = r.summary;
    md << "| " << r.name << " | " << weightsText(r.weights, ", ") << " | " << s.games << " | ";
    if (s.games == 0) {
      md << "not played yet | | | | | | | | | | |\n";
      continue;
    }
    md << formatWdl(s) << " | " << formatGoals(s) << " | "
       << fixed(100.0 * s.wins / s.games, 0) << " % [" << fixed(100.0 * r.win_interval.low, 0) << ", "
       << fixed(100.0 * r.win_interval.high, 0) << "] | " << fixed(r.mean_goal_difference, 2) << " | ";
    if (r.against_random)
      md << r.against_random->better << "-" << r.against_random->worse << "-" << r.against_random->ties << " | "
         << (r.against_random->p_value ? fixed(*r.against_random->p_value, 3) : std::string("-")) << " | ";
    else
      md << "(baseline) | | ";
    const PolicyBehaviour& b = r.behaviour;
    md << percentOf(b.dribbles, b.decisions) << " | " << percentOf(b.forward_passes, b.passes) << " | "
       << percentOf(b.backward_passes, b.passes) << " | " << percentOf(b.goalkeeper_passes, b.passes) << " | "
       << (r.episodes > 0 ? fixed(r.mean_length, 1) : std::string("-")) << " |\n";
  }
  return md.str();
}

std::string policyMapCsv(const std::vector<PolicyRow>& rows) {
  std::ostringstream csv;
  csv << "policy,source,w1,w2,w3,w4,w5,games,wins,draws,losses,goals_for,goals_against,win_rate,win_rate_low,"
         "win_rate_high,mean_goal_difference,paired_games,better,worse,ties,sign_test_p,decisions,dribble_share,"
         "passes,forward_share,back_share,goalkeeper_share,episodes,mean_L\n";
  for (const PolicyRow& r : rows) {
    const SeriesSummary& s = r.summary;
    const PolicyBehaviour& b = r.behaviour;
    // The source column: "fixed" for a w of the command line, else the --from folder (no commas).
    const std::string source = r.description.rfind("from ", 0) == 0 ? r.description.substr(5) : "fixed";
    csv << r.name << ',' << source << ',' << weightsText(r.weights, ",") << ',' << s.games << ',' << s.wins
        << ',' << s.draws << ',' << s.losses << ',' << s.goals_for << ',' << s.goals_against << ','
        << (s.games ? fixed(static_cast<double>(s.wins) / s.games, 4) : "") << ',' << fixed(r.win_interval.low, 4)
        << ',' << fixed(r.win_interval.high, 4) << ',' << (s.games ? fixed(r.mean_goal_difference, 4) : "") << ',';
    if (r.against_random)
      csv << r.against_random->pairs << ',' << r.against_random->better << ',' << r.against_random->worse << ','
          << r.against_random->ties << ','
          << (r.against_random->p_value ? fixed(*r.against_random->p_value, 6) : std::string()) << ',';
    else
      csv << ",,,,,";
    csv << b.decisions << ',' << share(b.dribbles, b.decisions) << ',' << b.passes << ','
        << share(b.forward_passes, b.passes) << ',' << share(b.backward_passes, b.passes) << ','
        << share(b.goalkeeper_passes, b.passes) << ',' << r.episodes << ','
        << (r.episodes ? fixed(r.mean_length, 3) : "") << "\n";
  }
  return csv.str();
}

std::vector<fs::path> writePolicyMapReport(const fs::path& out, const std::vector<PolicySpec>& policies) {
  const auto rows = buildPolicyRows(out, policies);
  const fs::path md = out / "policies.md", csv = out / "policies.csv";
  writeFileAtomically(md, policyMapMarkdown(rows));
  writeFileAtomically(csv, policyMapCsv(rows));
  return {md, csv};
}

}  // namespace pg::experiment
