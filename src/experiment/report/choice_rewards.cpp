#include "experiment/report/choice_rewards.h"

#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>
#include <vector>

#include "experiment/logs/decision_log.h"
#include "experiment/logs/episode_log.h"

#include "experiment/util/number_text.h"

namespace pg::experiment {
namespace fs = std::filesystem;
namespace {

constexpr int kGoalkeeperNumber = 1;

// The episode log runs on over all learning games; the cycle count starts again in every game.
std::vector<std::vector<EpisodeRow>> splitIntoGames(const std::vector<EpisodeRow>& rows) {
  std::vector<std::vector<EpisodeRow>> games;
  long last_end = -1;
  for (const EpisodeRow& row : rows) {
    if (games.empty() || row.begin < last_end) games.emplace_back();
    games.back().push_back(row);
    last_end = row.end;
  }
  return games;
}

const EpisodeRow* episodeOf(const std::vector<EpisodeRow>& game, int cycle) {
  for (const EpisodeRow& e : game)
    if (e.decisions > 0 && e.begin <= cycle && cycle <= e.end) return &e;
  return nullptr;
}

void add(RewardGroup& g, const EpisodeRow& e) {
  ++g.count;
  g.reward_sum += e.reward;
  g.length_sum += static_cast<double>(e.length);
}

// Sums for a Pearson correlation of U_j with r.
struct CorrelationSums {
  double n = 0, r = 0, rr = 0;
  std::array<double, 5> u{}, uu{}, ur{};

  void add(const std::array<double, 5>& heuristics, double reward) {
    n += 1;
    r += reward;
    rr += reward * reward;
    for (std::size_t j = 0; j < 5; ++j) {
      u[j] += heuristics[j];
      uu[j] += heuristics[j] * heuristics[j];
      ur[j] += heuristics[j] * reward;
    }
  }
  double correlation(std::size_t j) const {
    const double cov = n * ur[j] - u[j] * r;
    const double var_u = n * uu[j] - u[j] * u[j];
    const double var_r = n * rr - r * r;
    return var_u > 1e-12 && var_r > 1e-12 ? cov / std::sqrt(var_u * var_r) : 0.0;
  }
};

std::map<std::string, fs::path> learningGames(const fs::path& run) {
  std::map<std::string, fs::path> games;  // learn_001 ... sort as the games
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(run / "games", error))
    if (entry.path().filename().string().rfind("learn_", 0) == 0) games[entry.path().filename().string()] = entry.path();
  return games;
}

}  // namespace

ChoiceRewards analyseChoiceRewards(const fs::path& run) {
  ChoiceRewards result;
  CorrelationSums sums;
  const auto games = learningGames(run);
  for (const auto& [unum, episode_file] : findEpisodeLogs(run / "episodes")) {
    const auto episodes_by_game = splitIntoGames(readEpisodeLog(episode_file));
    std::size_t index = 0;
    for (const auto& [name, dir] : games) {
      const std::size_t game = index++;
      const fs::path decisions = dir / "decisions" / ("mf_" + std::to_string(unum) + ".csv");
      if (game >= episodes_by_game.size() || !fs::is_regular_file(decisions)) continue;
      for (const DecisionRow& d : readDecisionLog(decisions)) {
        const EpisodeRow* e = episodeOf(episodes_by_game[game], d.cycle);
        if (!e) {
          ++result.unmatched;
          continue;
        }
        ++result.matched;
        sums.add(d.heuristics, e->reward);
        if (d.dribble) add(result.dribbles, *e);
        else if (d.receiver == kGoalkeeperNumber) add(result.goalkeeper_passes, *e);
        else if (d.target.x() > d.passer.x()) add(result.forward_passes, *e);
        else add(result.backward_passes, *e);
      }
    }
  }
  for (std::size_t j = 0; j < 5; ++j) result.correlation[j] = sums.correlation(j);
  return result;
}

std::string choiceRewardsMarkdown(const ChoiceRewards& c) {
  std::ostringstream md;
  if (c.matched == 0) return "No decisions of the learning games could be matched with their episodes.\n";
  md << "| choice | decisions | mean r | mean L [cycles] |\n|---|---|---|---|\n";
  const auto row = [&](const char* name, const RewardGroup& g) {
    md << "| " << name << " | " << g.count << " | ";
    if (g.count == 0) {
      md << "- | - |\n";
      return;
    }
    const double n = static_cast<double>(g.count);
    md << fixed(g.reward_sum / n, 4) << " | " << fixed(g.length_sum / n, 1) << " |\n";
  };
  row("dribble", c.dribbles);
  row("pass forward (not to the goalkeeper)", c.forward_passes);
  row("pass back or square (not to the goalkeeper)", c.backward_passes);
  row("pass to the goalkeeper", c.goalkeeper_passes);
  md << "\nCorrelation of the chosen action's U_j with r over the " << c.matched << " decisions ("
     << c.unmatched << " more were made in possessions that never became episodes):\n\n"
     << "| U1 pass course | U2 nearest opponent | U3 crowding | U4 attack | U5 certainty |\n|---|---|---|---|---|\n|";
  for (double v : c.correlation) md << ' ' << (v >= 0 ? "+" : "") << fixed(v, 3) << " |";
  md << "\n";
  return md.str();
}

}  // namespace pg::experiment
