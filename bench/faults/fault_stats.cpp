// fault_stats: what a game under faults left behind, as one tab-separated row (bench/faults/run_faults.sh).
//
//   fault_stats GAME.rcg [--weights DIR] [--episodes DIR] [--decisions DIR] [--tsv-header]
//
// From the game log's show records (the server's own command counters per player):
//   players_alive   players whose counters still moved in the last 50 cycles of the game
//   no_body_cycles  player-cycles in which a present player's kick/dash/turn/catch/move/tackle
//                   counters did not move (time advanced by one between the two shows)
//   drop_balls      drop_ball play modes
// From the learners' files (the midfielders write them: mf_<unum>.csv as `experiment` names them):
//   episodes        rows of the episode logs
//   bad_L           episodes with L <= 0
//   overlapping     episodes that begin before the previous one of that player ended
//   twice_counted   episodes claiming more decisions than the decision log has in [begin, end],
//                   plus decision rows repeating the previous row's cycle
//   weights_ok / weights_torn  weights files that load / fail to load (learning/weights_store)
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "learning/weights_store.h"
#include "server/log/rcg_reader.h"

namespace {

namespace fs = std::filesystem;
using pg::server::RcgLog;
using pg::server::ShowFrame;

constexpr int kAliveWindow = 50;
constexpr int kBodyCounters[] = {0, 1, 2, 3, 4, 8};  // kick dash turn catch move tackle

struct Figures {
  int players_alive = 0, players_seen = 0;
  long no_body_cycles = 0, player_cycles = 0;
  int drop_balls = 0;
  long episodes = 0, bad_length = 0, overlapping = 0, twice_counted = 0;
  int weights_ok = 0, weights_torn = 0;
};

int bodyCount(const pg::server::ShowPlayer& p) {
  int sum = 0;
  for (int k : kBodyCounters) sum += p.counts[k];
  return sum;
}

int allCount(const pg::server::ShowPlayer& p) {
  int sum = 0;
  for (int c : p.counts) sum += c;
  return sum;
}

void readGame(const RcgLog& log, Figures& f) {
  for (const auto& [t, m] : log.playmodes) f.drop_balls += m == "drop_ball" ? 1 : 0;
  if (log.shows.empty()) return;
  const int last_time = log.shows.back().time;
  std::map<int, int> last_moved;  // player key -> last time any counter moved
  std::map<int, int> previous_all;
  for (std::size_t i = 1; i < log.shows.size(); ++i) {
    const ShowFrame& a = log.shows[i - 1];
    const ShowFrame& b = log.shows[i];
    for (std::size_t k = 0; k < b.players.size(); ++k) {
      const auto& pb = b.players[k];
      const auto& pa = a.players[k];
      if (pb.unum <= 0) continue;
      const int key = (pb.side == pg::Side::Left ? 0 : 100) + pb.unum;
      if (allCount(pb) != previous_all[key]) last_moved[key] = b.time;
      previous_all[key] = allCount(pb);
      if (b.time != a.time + 1 || pa.unum != pb.unum) continue;
      ++f.player_cycles;
      if (bodyCount(pb) == bodyCount(pa)) ++f.no_body_cycles;
    }
  }
  f.players_seen = static_cast<int>(last_moved.size());
  for (const auto& [key, t] : last_moved) f.players_alive += t > last_time - kAliveWindow ? 1 : 0;
}

std::vector<std::vector<std::string>> csvRows(const fs::path& path) {
  std::vector<std::vector<std::string>> rows;
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::vector<std::string> fields;
    std::istringstream s(line);
    std::string field;
    while (std::getline(s, field, ',')) fields.push_back(field);
    if (!fields.empty()) rows.push_back(fields);
  }
  return rows;
}

long number(const std::string& text) {
  try {
    return std::stol(text);
  } catch (const std::exception&) {
    return -1;
  }
}

void readLearners(const fs::path& episodes_dir, const fs::path& decisions_dir, Figures& f) {
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(episodes_dir, error)) {
    if (entry.path().extension() != ".csv") continue;
    const auto episodes = csvRows(entry.path());
    std::vector<long> decision_cycles;
    if (!decisions_dir.empty()) {
      for (const auto& row : csvRows(decisions_dir / entry.path().filename())) decision_cycles.push_back(number(row[0]));
      for (std::size_t i = 1; i < decision_cycles.size(); ++i)
        f.twice_counted += decision_cycles[i] == decision_cycles[i - 1] ? 1 : 0;
    }
    long previous_end = -1;
    for (const auto& row : episodes) {
      if (row.size() < 6) {
        ++f.bad_length;  // a torn row counts as broken
        continue;
      }
      ++f.episodes;
      const long begin = number(row[1]), end = number(row[2]), length = number(row[3]), decisions = number(row[5]);
      if (length <= 0) ++f.bad_length;
      if (begin <= previous_end && begin >= 0) ++f.overlapping;
      previous_end = end;
      if (!decisions_dir.empty()) {
        long logged = 0;
        for (long c : decision_cycles) logged += c >= begin && c <= end ? 1 : 0;
        if (decisions > logged) ++f.twice_counted;
      }
    }
  }
}

void readWeights(const fs::path& dir, Figures& f) {
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(dir, error)) {
    if (entry.path().extension() != ".weights") continue;
    const std::string stem = entry.path().stem().string();  // midfielder_<unum>
    const int unum = static_cast<int>(number(stem.substr(stem.find('_') + 1)));
    try {
      if (pg::learning::loadWeights(entry.path(), unum)) ++f.weights_ok;
      else ++f.weights_torn;
    } catch (const std::exception& e) {
      std::cerr << "fault_stats: " << e.what() << "\n";
      ++f.weights_torn;
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::string rcg;
  fs::path weights, episodes, decisions;
  bool header = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--tsv-header") header = true;
    else if (a == "--weights" && i + 1 < argc) weights = argv[++i];
    else if (a == "--episodes" && i + 1 < argc) episodes = argv[++i];
    else if (a == "--decisions" && i + 1 < argc) decisions = argv[++i];
    else if (rcg.empty() && a.rfind("--", 0) != 0) rcg = a;
    else {
      std::cerr << "usage: fault_stats GAME.rcg [--weights DIR] [--episodes DIR] [--decisions DIR] [--tsv-header]\n";
      return 2;
    }
  }
  if (header)
    std::printf("players_alive\tplayers_seen\tno_body_cycles\tplayer_cycles\tdrop_balls\tepisodes\tbad_L\t"
                "overlapping\ttwice_counted\tweights_ok\tweights_torn\n");
  if (rcg.empty()) return header ? 0 : 2;
  std::string error;
  const auto log = pg::server::readRcg(rcg, &error);
  if (!log) {
    std::cerr << "fault_stats: " << error << "\n";
    return 1;
  }
  Figures f;
  readGame(*log, f);
  if (!episodes.empty()) readLearners(episodes, decisions, f);
  if (!weights.empty()) readWeights(weights, f);
  std::printf("%d\t%d\t%ld\t%ld\t%d\t%ld\t%ld\t%ld\t%ld\t%d\t%d\n", f.players_alive, f.players_seen, f.no_body_cycles,
              f.player_cycles, f.drop_balls, f.episodes, f.bad_length, f.overlapping, f.twice_counted, f.weights_ok,
              f.weights_torn);
  return 0;
}
