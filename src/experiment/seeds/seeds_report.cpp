#include "experiment/seeds/seeds_report.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "experiment/logs/episode_log.h"
#include "experiment/report/figures.h"
#include "experiment/report/run_report.h"
#include "experiment/results/results_file.h"
#include "experiment/seeds/seed_runs.h"
#include "experiment/series/evaluation_series.h"
#include "experiment/series/learning_series.h"
#include "experiment/util/files.h"
#include "experiment/util/number_text.h"

namespace pg::experiment {
namespace fs = std::filesystem;
namespace {

double winRate(const SeriesSummary& s) { return s.games > 0 ? static_cast<double>(s.wins) / s.games : 0.0; }

void addTo(SeriesSummary& total, const SeriesSummary& s) {
  total.games += s.games;
  total.wins += s.wins;
  total.draws += s.draws;
  total.losses += s.losses;
  total.goals_for += s.goals_for;
  total.goals_against += s.goals_against;
}

std::string percent(double rate) { return fixed(100.0 * rate, 0) + " %"; }

}  // namespace

std::vector<SeedsRow> buildSeedsTable(const std::map<int, std::map<int, std::vector<GameRecord>>>& results) {
  std::map<int, SeedsRow> by_n;
  for (const auto& [seed, per_n] : results)
    for (const auto& [n, records] : per_n) {
      if (records.empty()) continue;
      SeedsRow& row = by_n[n];
      row.n = n;
      row.by_seed[seed] = summarize(records);
    }
  std::vector<SeedsRow> rows;
  for (auto& [n, row] : by_n) {
    std::vector<double> rates;
    for (const auto& [seed, s] : row.by_seed) {
      addTo(row.pooled, s);
      rates.push_back(winRate(s));
    }
    row.pooled_interval = wilsonInterval(row.pooled.wins, row.pooled.games);
    row.min_rate = *std::min_element(rates.begin(), rates.end());
    row.max_rate = *std::max_element(rates.begin(), rates.end());
    if (rates.size() >= 2) {
      double mean = 0.0;
      for (double r : rates) mean += r / static_cast<double>(rates.size());
      double squares = 0.0;
      for (double r : rates) squares += (r - mean) * (r - mean);
      row.sd_rate = std::sqrt(squares / static_cast<double>(rates.size() - 1));
    }
    rows.push_back(row);
  }
  return rows;
}

std::string seedsMarkdown(const std::vector<SeedsRow>& rows, const std::vector<int>& seeds) {
  std::ostringstream md;
  md << "# Table 1 over independent learning runs\n\n"
     << "Each seed is a learning run of its own (seed_S/, base seed 1 + (S - 1) x 1 000 000) with its own "
        "evaluations. W-D-L of the team with the weights after N learning games against the random-pass team; "
        "pooled: all seeds' games together, with the 95 % Wilson interval of the win rate (which treats the "
        "pooled games as independent, so it is narrower than the spread across seeds warrants when the runs "
        "differ); spread: the win rate's range and standard deviation across seeds.\n\n| N |";
  for (const int seed : seeds) md << " seed " << seed << " |";
  md << " pooled W-D-L | pooled goals | pooled win rate [95 % CI] | win rate across seeds (min-max, sd) |\n|---|";
  for (std::size_t i = 0; i < seeds.size(); ++i) md << "---|";
  md << "---|---|---|---|\n";
  if (rows.empty()) md << "\nNo evaluation games yet.\n";
  for (const SeedsRow& row : rows) {
    md << "| " << row.n << " |";
    for (const int seed : seeds) {
      const auto s = row.by_seed.find(seed);
      md << " " << (s == row.by_seed.end() ? std::string("-") : formatWdl(s->second) + " (" + formatGoals(s->second) + ")")
         << " |";
    }
    md << " " << formatWdl(row.pooled) << " | " << formatGoals(row.pooled) << " | " << percent(winRate(row.pooled))
       << " [" << fixed(100.0 * row.pooled_interval.low, 0) << ", " << fixed(100.0 * row.pooled_interval.high, 0)
       << "] | " << percent(row.min_rate) << " - " << percent(row.max_rate) << ", sd "
       << (row.sd_rate ? fixed(100.0 * *row.sd_rate, 1) + " %" : std::string("-")) << " |\n";
  }
  return md.str();
}

std::string seedsCsv(const std::vector<SeedsRow>& rows, const std::vector<int>& seeds) {
  std::ostringstream csv;
  csv << "n";
  for (const int seed : seeds)
    csv << ",seed" << seed << "_games,seed" << seed << "_wins,seed" << seed << "_draws,seed" << seed << "_losses,seed"
        << seed << "_goals_for,seed" << seed << "_goals_against";
  csv << ",pooled_games,pooled_wins,pooled_draws,pooled_losses,pooled_goals_for,pooled_goals_against,pooled_win_rate,"
         "pooled_win_rate_low,pooled_win_rate_high,seeds,win_rate_min,win_rate_max,win_rate_sd\n";
  for (const SeedsRow& row : rows) {
    csv << row.n;
    for (const int seed : seeds) {
      const auto s = row.by_seed.find(seed);
      if (s == row.by_seed.end()) {
        csv << ",,,,,,";
        continue;
      }
      csv << ',' << s->second.games << ',' << s->second.wins << ',' << s->second.draws << ',' << s->second.losses << ','
          << s->second.goals_for << ',' << s->second.goals_against;
    }
    const SeriesSummary& p = row.pooled;
    csv << ',' << p.games << ',' << p.wins << ',' << p.draws << ',' << p.losses << ',' << p.goals_for << ','
        << p.goals_against << ',' << fixed(winRate(p), 4) << ',' << fixed(row.pooled_interval.low, 4) << ','
        << fixed(row.pooled_interval.high, 4) << ',' << row.by_seed.size() << ',' << fixed(row.min_rate, 4) << ','
        << fixed(row.max_rate, 4) << ',' << (row.sd_rate ? fixed(*row.sd_rate, 4) : std::string()) << "\n";
  }
  return csv.str();
}

namespace {

// Fig. 3 of every seed in one picture: a panel per weight, a curve per seed.
void drawSeedsFig3(const fs::path& out, const std::vector<int>& seeds, int unum, std::vector<fs::path>& written,
                   std::ostream& log) {
  const fs::path figure_dir = out / "figures_seeds";
  fs::create_directories(figure_dir);
  std::vector<std::pair<int, fs::path>> data;
  for (const int seed : seeds) {
    const fs::path episodes = LearningLayout(seedFolder(out, seed)).episodes() / ("mf_" + std::to_string(unum) + ".csv");
    if (!fs::exists(episodes)) continue;
    const fs::path file = figure_dir / ("weights_seed" + std::to_string(seed) + "_mf_" + std::to_string(unum) + ".dat");
    std::ofstream dat(file);
    dat << "# episode_count w1 w2 w3 w4 w5 of midfielder " << unum << ", seed " << seed << "\n";
    long count = 0;
    for (const EpisodeRow& row : readEpisodeLog(episodes)) {
      dat << ++count;
      for (const double w : row.weights) dat << ' ' << w;
      dat << '\n';
    }
    data.emplace_back(seed, file);
  }
  if (data.empty()) {
    log << "table1: no episode log of midfielder " << unum << " in any seed yet: no fig3_seeds.png\n";
    return;
  }
  const std::string terminal = gnuplotPngTerminal();
  if (terminal.empty()) {
    log << "table1: gnuplot with a png terminal is not available; fig3_seeds data files only\n";
    return;
  }
  const fs::path png = out / "fig3_seeds.png";
  std::ostringstream script;
  script << gnuplotPngHeader(terminal, png) << "set multiplot layout 2,3 title 'Fig. 3 per seed: weights of MF\\_"
         << unum << "'\nset grid\nset key top left\nset xlabel 'episodes'\n"
         // Five panels share the width: a run's 4 000-5 000 episodes as upright labels overlap.
         << "set xtics rotate by -45\n";
  for (int j = 1; j <= 5; ++j) {
    script << "set title 'w" << j << "'\nplot ";
    for (std::size_t k = 0; k < data.size(); ++k)
      script << (k ? ", " : "") << "'" << data[k].second.string() << "' using 1:" << j + 1 << " with lines lw 2 title 'seed "
             << data[k].first << "'";
    script << "\n";
  }
  script << "unset multiplot\n";
  if (runGnuplotScript(script.str(), figure_dir, "fig3_seeds"))
    written.push_back(png);
  else
    log << "table1: gnuplot failed on fig3_seeds.gp, see " << (figure_dir / "gnuplot.log").string() << "\n";
}

}  // namespace

std::vector<fs::path> writeSeedsReport(const fs::path& out, const std::vector<int>& seeds,
                                       const std::vector<int>& checkpoints, std::ostream& log, int fig3_unum) {
  std::map<int, std::map<int, std::vector<GameRecord>>> results;
  for (const int seed : seeds)
    for (const int n : checkpoints) {
      const fs::path csv = evaluationResults(evaluationFolder(seedFolder(out, seed), n));
      if (fs::exists(csv)) results[seed][n] = loadResults(csv, evaluationCsvHeader()).records;
    }
  const auto rows = buildSeedsTable(results);
  std::vector<fs::path> written{out / "seeds.md", out / "seeds.csv"};
  writeFileAtomically(written[0], seedsMarkdown(rows, seeds));
  writeFileAtomically(written[1], seedsCsv(rows, seeds));
  drawSeedsFig3(out, seeds, fig3_unum, written, log);
  return written;
}

}  // namespace pg::experiment
