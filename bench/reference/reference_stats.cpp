// The reference comparison's figures (issue 21, docs/reference-game.md), from the game logs that
// bench/reference/play_games.sh keeps:
//
//   reference_stats game GAME.rcg [--episodes FILE]   one game's figures (figure,value)
//   reference_stats analyse DIR         every DIR/game-NN/*.rcg -> DIR/game-NN.csv (+ .episodes.csv),
//                                       then DIR/pairing.csv and DIR/games.csv; prints the table
//   reference_stats table DIR           the table of DIR/game-NN.csv (no game log needed)
//   reference_stats compare DIR_A DIR_B both tables side by side, Welch's t test of each difference,
//                                       and whether B's mean lies in A's 95 % interval
//
// Each game is one sample; intervals are Student's t 95 % intervals of the mean over games.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "over_games.h"
#include "reference_figures.h"

namespace fs = std::filesystem;
using pg::reference::Figures;
using pg::reference::Sample;

namespace {

const char* kUsage =
    "usage: reference_stats game GAME.rcg [--episodes FILE]\n"
    "       reference_stats analyse DIR\n"
    "       reference_stats table DIR\n"
    "       reference_stats compare DIR_A DIR_B\n";

const char* endName(pg::learning::EpisodeEnd e) {
  switch (e) {
    case pg::learning::EpisodeEnd::OpponentKeeps: return "opponent_keeps";
    case pg::learning::EpisodeEnd::RefereeAward: return "referee_award";
    case pg::learning::EpisodeEnd::Goal: return "goal";
    case pg::learning::EpisodeEnd::HalfTime: return "half_time";
    case pg::learning::EpisodeEnd::TimeOver: return "time_over";
    case pg::learning::EpisodeEnd::GameEnd: return "game_end";
  }
  return "?";
}

std::string number(double v) {
  if (std::isnan(v)) return "nan";
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

std::optional<pg::server::RcgLog> load(const fs::path& rcg) {
  std::string error;
  auto log = pg::server::readRcg(rcg.string(), &error);
  if (!log) std::cerr << "reference_stats: " << error << "\n";
  return log;
}

void writeEpisodes(const pg::server::RcgLog& log, const fs::path& file) {
  std::ofstream out(file);
  out << "side,begin,end,L,end_reason\n";
  for (const auto& e : pg::reference::episodesOf(log))
    out << (e.side == pg::Side::Left ? "l" : "r") << "," << e.episode.begin << "," << e.episode.end << ","
        << e.episode.length() << "," << endName(e.episode.reason) << "\n";
}

void writeGameCsv(const pg::server::RcgLog& log, const Figures& figures, const fs::path& rcg, std::ostream& out) {
  const auto s = pg::reference::summaryOf(log);
  out << "# left=" << s.left << " right=" << s.right << " score=" << s.left_goals << "-" << s.right_goals
      << " cycles=" << s.last_time << " rcg=" << rcg.string() << "\n";
  out << "figure,value\n";
  for (const auto& [name, value] : figures) out << name << "," << number(value) << "\n";
}

struct GameCsv {
  std::string name, comment;
  Figures figures;
};

std::optional<GameCsv> readGameCsv(const fs::path& file) {
  std::ifstream in(file);
  if (!in) return std::nullopt;
  GameCsv g;
  g.name = file.stem().string();
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    if (line[0] == '#') {
      g.comment = line.substr(2);
      continue;
    }
    if (line == "figure,value") continue;
    const auto comma = line.find(',');
    if (comma == std::string::npos) {
      std::cerr << "reference_stats: " << file.string() << ": malformed line '" << line << "'\n";
      return std::nullopt;
    }
    const std::string value = line.substr(comma + 1);
    g.figures.emplace_back(line.substr(0, comma), value == "nan" ? std::nan("") : std::stod(value));
  }
  return g;
}

std::vector<fs::path> gameCsvs(const fs::path& dir) {
  std::vector<fs::path> out;
  const std::regex name("game-[0-9]+\\.csv");
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (std::regex_match(e.path().filename().string(), name)) out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

// The figures of a pairing over its games: names in first-seen order, a value per game.
struct Pairing {
  std::vector<GameCsv> games;
  std::vector<std::string> names;
  std::map<std::string, std::vector<double>> values;
};

std::optional<Pairing> readPairing(const fs::path& dir) {
  Pairing p;
  for (const fs::path& f : gameCsvs(dir)) {
    auto g = readGameCsv(f);
    if (!g) return std::nullopt;
    p.games.push_back(std::move(*g));
  }
  if (p.games.empty()) {
    std::cerr << "reference_stats: no game-NN.csv in " << dir.string() << " (run analyse first)\n";
    return std::nullopt;
  }
  for (const GameCsv& g : p.games)
    for (const auto& [name, v] : g.figures)
      if (!p.values.count(name)) {
        p.names.push_back(name);
        p.values[name] = {};
      }
  for (const GameCsv& g : p.games) {
    std::map<std::string, double> have(g.figures.begin(), g.figures.end());
    for (const std::string& name : p.names) {
      const auto it = have.find(name);
      p.values[name].push_back(it != have.end() ? it->second
                                                : (pg::reference::isCount(name) ? 0.0 : std::nan("")));
    }
  }
  return p;
}

// The share of all goals of the pairing by scorer number (pooled over games).
std::string scorerShares(const Pairing& p) {
  double goals = 0;
  for (double g : p.values.count("goals") ? p.values.at("goals") : std::vector<double>{}) goals += g;
  std::ostringstream out;
  out << "share of the " << goals << " goals by scorer number:";
  for (const std::string& name : p.names) {
    if (name.rfind("scorer.", 0) != 0) continue;
    double n = 0;
    for (double v : p.values.at(name)) n += std::isnan(v) ? 0 : v;
    if (n > 0 && goals > 0) out << " " << name.substr(7) << " " << std::lround(100 * n / goals) << " %";
  }
  return out.str();
}

bool allZero(const std::vector<double>& v) {
  return std::all_of(v.begin(), v.end(), [](double x) { return x == 0; });
}

void printTable(const fs::path& dir, const Pairing& p) {
  std::printf("pairing %s: %zu games; mean over games, 95 %% Student t interval (n-1 df), sd\n",
              dir.string().c_str(), p.games.size());
  for (const GameCsv& g : p.games) std::printf("  %s: %s\n", g.name.c_str(), g.comment.c_str());
  std::printf("%-28s %4s %10s %23s %10s\n", "figure", "n", "mean", "95 % interval", "sd");
  for (const std::string& name : p.names) {
    const Sample s = pg::reference::sampleOf(p.values.at(name));
    std::printf("%-28s %4d %10.3f   [%9.3f, %9.3f] %10.3f\n", name.c_str(), s.n, s.mean, s.low, s.high, s.sd);
  }
  std::printf("%s\n", scorerShares(p).c_str());
}

void writePairingCsv(const fs::path& dir, const Pairing& p) {
  std::ofstream out(dir / "pairing.csv");
  out << "figure,n,mean,sd,ci95_low,ci95_high\n";
  for (const std::string& name : p.names) {
    const Sample s = pg::reference::sampleOf(p.values.at(name));
    out << name << "," << s.n << "," << number(s.mean) << "," << number(s.sd) << "," << number(s.low) << ","
        << number(s.high) << "\n";
  }
  std::ofstream wide(dir / "games.csv");
  wide << "game";
  for (const std::string& name : p.names) wide << "," << name;
  wide << "\n";
  for (std::size_t i = 0; i < p.games.size(); ++i) {
    wide << p.games[i].name;
    for (const std::string& name : p.names) wide << "," << number(p.values.at(name)[i]);
    wide << "\n";
  }
}

int analyse(const fs::path& dir) {
  const std::regex name("game-[0-9]+");
  std::vector<fs::path> games;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.is_directory() && std::regex_match(e.path().filename().string(), name)) games.push_back(e.path());
  if (ec) {
    std::cerr << "reference_stats: cannot read " << dir.string() << ": " << ec.message() << "\n";
    return 1;
  }
  std::sort(games.begin(), games.end());
  for (const fs::path& g : games) {
    std::optional<fs::path> rcg;
    for (const auto& e : fs::directory_iterator(g))
      if (e.path().extension() == ".rcg" && e.path().stem() != "incomplete") rcg = e.path();
    if (!rcg) {
      std::cerr << "reference_stats: " << g.string() << " has no finished .rcg; left out\n";
      continue;
    }
    const auto log = load(*rcg);
    if (!log) continue;
    // A game in which a team's programs stopped is no game of that team: its figures go to
    // game-NN.excluded.csv, outside the table.
    const auto silent = pg::reference::silentFrom(*log);
    std::string csv_name = g.filename().string() + ".csv";
    if (silent[0] >= 0 || silent[1] >= 0) {
      csv_name = g.filename().string() + ".excluded.csv";
      std::cerr << "reference_stats: " << g.filename().string() << " left out: the "
                << (silent[0] >= 0 ? "left" : "right") << " team sent no command from cycle "
                << (silent[0] >= 0 ? silent[0] : silent[1]) << " on\n";
    }
    std::filesystem::remove(dir / (g.filename().string() + ".csv"));
    std::filesystem::remove(dir / (g.filename().string() + ".excluded.csv"));
    std::ofstream out(dir / csv_name);
    if (silent[0] >= 0 || silent[1] >= 0)
      out << "# excluded: the " << (silent[0] >= 0 ? "left" : "right") << " team sent no command from cycle "
          << (silent[0] >= 0 ? silent[0] : silent[1]) << " on\n";
    writeGameCsv(*log, pg::reference::figuresOf(*log), *rcg, out);
    writeEpisodes(*log, dir / (g.filename().string() + ".episodes.csv"));
  }
  const auto p = readPairing(dir);
  if (!p) return 1;
  writePairingCsv(dir, *p);
  printTable(dir, *p);
  return 0;
}

int compare(const fs::path& a_dir, const fs::path& b_dir) {
  const auto a = readPairing(a_dir);
  const auto b = readPairing(b_dir);
  if (!a || !b) return 1;
  std::printf("A = %s (%zu games), B = %s (%zu games)\n", a_dir.string().c_str(), a->games.size(),
              b_dir.string().c_str(), b->games.size());
  std::printf("mean over games with the 95 %% Student t interval; Welch's t test of B - A (two-sided p);\n"
              "'out' marks a B mean outside A's interval, '**' a difference at the 1 %% level (p < 0.01)\n");
  std::printf("%-26s %9s %21s %9s %21s %8s %8s %s\n", "figure", "A mean", "A 95 %", "B mean", "B 95 %", "t",
              "p", "");
  std::vector<std::string> names = a->names;
  for (const std::string& n : b->names)
    if (!a->values.count(n)) names.push_back(n);
  int outside = 0, zero = 0, significant = 0;
  for (const std::string& name : names) {
    const auto values = [&](const Pairing& p) {
      const auto it = p.values.find(name);
      if (it != p.values.end()) return it->second;
      return std::vector<double>(p.games.size(), pg::reference::isCount(name) ? 0.0 : std::nan(""));
    };
    if (allZero(values(*a)) && allZero(values(*b))) {
      ++zero;
      continue;
    }
    const Sample sa = pg::reference::sampleOf(values(*a));
    const Sample sb = pg::reference::sampleOf(values(*b));
    const auto w = pg::reference::welch(sb, sa);
    const bool out = !(sb.mean >= sa.low && sb.mean <= sa.high);
    outside += out ? 1 : 0;
    const bool differs = w.p < 0.01;  // the difference is significant at the 1 % level
    significant += differs ? 1 : 0;
    std::printf("%-26s %9.3f [%8.3f,%9.3f] %9.3f [%8.3f,%9.3f] %8.2f %8.4f %s%s\n", name.c_str(), sa.mean, sa.low,
                sa.high, sb.mean, sb.low, sb.high, w.t, w.p, out ? "out" : "", differs ? " **" : "");
  }
  std::printf("%d of %zu figures of B lie outside A's interval (%d figures, 0 in every game of both, not shown)\n",
              outside, names.size() - zero, zero);
  std::printf("%d of the %zu figures differ at the 1 %% level (Welch p < 0.01, marked **)\n", significant,
              names.size() - zero);
  std::printf("A: %s\nB: %s\n", scorerShares(*a).c_str(), scorerShares(*b).c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help") {
    std::cout << kUsage;
    return args.empty() ? 2 : 0;
  }
  if (args[0] == "game" && (args.size() == 2 || (args.size() == 4 && args[2] == "--episodes"))) {
    const auto log = load(args[1]);
    if (!log) return 1;
    writeGameCsv(*log, pg::reference::figuresOf(*log), args[1], std::cout);
    if (args.size() == 4) writeEpisodes(*log, args[3]);
    return 0;
  }
  if (args[0] == "analyse" && args.size() == 2) return analyse(args[1]);
  if (args[0] == "table" && args.size() == 2) {
    const auto p = readPairing(args[1]);
    if (!p) return 1;
    printTable(args[1], *p);
    return 0;
  }
  if (args[0] == "compare" && args.size() == 3) return compare(args[1], args[2]);
  std::cerr << kUsage;
  return 2;
}
