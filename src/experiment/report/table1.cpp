#include "experiment/report/table1.h"

#include <cstdio>
#include <sstream>

#include "experiment/util/number_text.h"

namespace pg::experiment {
namespace {

std::string pValueText(const std::optional<double>& p) {
  if (!p) return "-";
  if (*p < 0.0001) return "<0.0001";
  return fixed(*p, 4);
}

std::string paperWinRate(const PaperRow& p) {
  const int games = p.wins + p.draws + p.losses;
  return games > 0 ? fixed(static_cast<double>(p.wins) / games, 2) : "-";
}

}  // namespace

const std::vector<PaperRow>& paperTable1() {
  static const std::vector<PaperRow> rows = {
      {0, 14, 5, 11, 31, 24}, {5, 22, 2, 6, 59, 23}, {10, 23, 2, 5, 51, 17},
      {30, 23, 1, 6, 46, 15}, {50, 26, 0, 4, 54, 19}};
  return rows;
}

std::vector<Table1Row> buildTable1(const std::map<int, std::vector<GameRecord>>& results_by_n) {
  std::optional<SeriesSummary> reference;
  if (const auto it = results_by_n.find(0); it != results_by_n.end() && !it->second.empty())
    reference = summarize(it->second);
  std::vector<Table1Row> rows;
  for (const auto& [n, records] : results_by_n) {
    Table1Row row;
    row.n = n;
    row.ours = summarize(records);
    row.win_rate_interval = wilsonInterval(row.ours.wins, row.ours.games);
    // A reference rate of 0 or 1 makes every outcome certain or impossible: no test is meaningful.
    if (n != 0 && reference && row.ours.games > 0 && reference->wins > 0 && reference->wins < reference->games) {
      const double p0 = static_cast<double>(reference->wins) / reference->games;
      row.p_value = binomialUpperTail(row.ours.wins, row.ours.games, p0);
    }
    for (const PaperRow& p : paperTable1())
      if (p.n == n) row.paper = p;
    rows.push_back(row);
  }
  return rows;
}

std::string table1Markdown(const std::vector<Table1Row>& rows) {
  std::ostringstream md;
  md << "| N | games | W-D-L | goals | win rate [95 % Wilson] | p (wins vs N=0 rate) | paper W-D-L | paper goals | "
        "paper win rate |\n"
     << "|---|---|---|---|---|---|---|---|---|\n";
  for (const Table1Row& r : rows) {
    const double rate = r.ours.games > 0 ? static_cast<double>(r.ours.wins) / r.ours.games : 0.0;
    md << "| " << r.n << " | " << r.ours.games << " | ";
    if (r.ours.games == 0)
      md << "not played | - | - | - | ";
    else
      md << formatWdl(r.ours) << " | " << formatGoals(r.ours) << " | " << fixed(rate, 2) << " ["
         << fixed(r.win_rate_interval.low, 2) << ", " << fixed(r.win_rate_interval.high, 2) << "] | "
         << pValueText(r.p_value) << " | ";
    if (r.paper) {
      md << r.paper->wins << '-' << r.paper->draws << '-' << r.paper->losses << " | " << r.paper->goals_for << '-'
         << r.paper->goals_against << " | " << paperWinRate(*r.paper) << " |\n";
    } else {
      md << "- | - | - |\n";
    }
  }
  return md.str();
}

std::string table1Csv(const std::vector<Table1Row>& rows) {
  std::ostringstream csv;
  csv << "n,games,wins,draws,losses,goals_for,goals_against,win_rate,wilson_low,wilson_high,p_value,"
         "paper_wins,paper_draws,paper_losses,paper_goals_for,paper_goals_against\n";
  for (const Table1Row& r : rows) {
    const double rate = r.ours.games > 0 ? static_cast<double>(r.ours.wins) / r.ours.games : 0.0;
    csv << r.n << ',' << r.ours.games << ',' << r.ours.wins << ',' << r.ours.draws << ',' << r.ours.losses << ','
        << r.ours.goals_for << ',' << r.ours.goals_against << ',' << fixed(rate, 4) << ','
        << fixed(r.win_rate_interval.low, 4) << ',' << fixed(r.win_rate_interval.high, 4) << ','
        << (r.p_value ? fixed(*r.p_value, 6) : std::string()) << ',';
    if (r.paper)
      csv << r.paper->wins << ',' << r.paper->draws << ',' << r.paper->losses << ',' << r.paper->goals_for << ','
          << r.paper->goals_against;
    else
      csv << ",,,,";
    csv << '\n';
  }
  return csv.str();
}

}  // namespace pg::experiment
