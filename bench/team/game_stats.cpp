// Per-game statistics from a game log (.rcg, ours or the real rcssserver's) and the players' log
// folders written by scripts/start_team.sh: score, passes, shots, play-mode cycles, set plays and how
// long each took to be taken, drop balls, back passes, free-kick faults, players that ended badly.
//
//   game_stats GAME.rcg [--players DIR]... [--tsv] [--tsv-header]
//
// Touches are read from the player state bits of each show record (kick, tackle, catch: the step
// that led to that record). A "possession" is a run of touches by one player; it ends with the next
// touch by another player or a stop of play. Its last kick is classified by the ball's motion after
// it: a shot if the noise-free ball path crosses the opponent goal line near the mouth, a dribble if
// slow (< 1.2 m/cycle at the kick), a pass otherwise. A pass is completed when the next touch is a
// teammate's, intercepted when it is an opponent's, and "lost" when play stops first (ball out, ...).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "rcg_touches.h"
#include "server/log/rcg_reader.h"

namespace {

using pg::server::RcgLog;
using pg::server::ShowFrame;

constexpr double kBallDecay = 0.94;
constexpr double kGoalLineX = 52.5;
constexpr double kShotHalfWidth = 7.01 + 1.0;  // the mouth plus a little (a shot just wide is still a shot)
constexpr double kDribbleSpeed = 1.2;

struct TeamFigures {
  int goals = 0, passes = 0, completed = 0, intercepted = 0, lost = 0, shots = 0, dribbles = 0;
  int back_passes = 0, free_kick_faults = 0, catches = 0, kicks = 0;
};

struct SetPlayFigures {
  int count = 0, total_cycles = 0, max_cycles = 0;
};

using pg::bench::Touch;

bool isSetPlayMode(const std::string& m) {
  for (const char* p : {"kick_off_", "kick_in_", "corner_kick_", "goal_kick_", "free_kick_", "indirect_free_kick_"})
    if (m.rfind(p, 0) == 0 && m.find("fault") == std::string::npos) return true;
  return false;
}

std::string setPlayKind(const std::string& m) { return m.substr(0, m.size() - 2); }  // drops "_l"/"_r"

bool isShot(const Touch& t) {
  // The show holds the velocity after the step (already decayed once); the ball went from bx - v/decay.
  const double vx = t.bvx, vy = t.bvy;
  const double dir = t.side == 0 ? 1.0 : -1.0;
  if (vx * dir <= 0.0) return false;
  const double dx = dir * kGoalLineX - t.bx;
  const double steps_x = dx / vx;  // linear estimate of where it crosses
  const double y_cross = t.by + vy * steps_x;
  if (std::fabs(y_cross) > kShotHalfWidth) return false;
  const double reach = std::hypot(vx, vy) / (1.0 - kBallDecay);  // total distance still to travel
  return reach >= std::hypot(dx, vy * steps_x) - 1.0;
}

struct PlayerEnd {
  std::string name;
  int exit_code = 0;
  bool known = false;
  std::string first_error;
};

// start_team.sh writes player-NN.log (the player's output) and player-NN.exit (its exit code).
std::vector<PlayerEnd> readPlayerFolder(const std::string& dir) {
  std::vector<PlayerEnd> out;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    const std::string path = entry.path().string();
    if (entry.path().extension() != ".log" || entry.path().filename().string().rfind("player-", 0) != 0) continue;
    PlayerEnd p;
    p.name = entry.path().parent_path().filename().string() + "/" + entry.path().stem().string();
    std::ifstream log(path);
    std::string line;
    while (std::getline(log, line)) {
      if (line.find("connected as") != std::string::npos) continue;
      if (line.find("error") != std::string::npos || line.find("failed") != std::string::npos ||
          line.find("no message from the server") != std::string::npos || line.find("no init") != std::string::npos) {
        if (p.first_error.empty()) p.first_error = line;
      }
    }
    std::ifstream code(entry.path().parent_path() / (entry.path().stem().string() + ".exit"));
    if (code >> p.exit_code) p.known = true;
    out.push_back(p);
  }
  std::sort(out.begin(), out.end(), [](const PlayerEnd& a, const PlayerEnd& b) { return a.name < b.name; });
  return out;
}

struct GameFigures {
  std::string left = "?", right = "?";
  std::array<TeamFigures, 2> team{};
  std::map<std::string, int> mode_cycles;
  std::map<std::string, SetPlayFigures> set_plays;
  int drop_balls = 0, drop_balls_after_set_play = 0;
  int last_time = 0;
};

GameFigures analyse(const RcgLog& log) {
  GameFigures g;
  if (!log.teams.empty()) {
    g.left = log.teams.back().left;
    g.right = log.teams.back().right;
  }
  // Play modes: count cycles per mode and the set plays' durations.
  for (std::size_t i = 0; i < log.playmodes.size(); ++i) {
    const auto& [t, m] = log.playmodes[i];
    const int end = i + 1 < log.playmodes.size() ? log.playmodes[i + 1].first
                                                  : (log.shows.empty() ? t : log.shows.back().time);
    g.mode_cycles[m] += std::max(0, end - t);
    if (m == "goal_l") ++g.team[0].goals;
    if (m == "goal_r") ++g.team[1].goals;
    if (m == "back_pass_l") ++g.team[0].back_passes;  // committed by the left team
    if (m == "back_pass_r") ++g.team[1].back_passes;
    if (m == "free_kick_fault_l") ++g.team[0].free_kick_faults;
    if (m == "free_kick_fault_r") ++g.team[1].free_kick_faults;
    if (m == "drop_ball") {
      ++g.drop_balls;
      if (i > 0 && isSetPlayMode(log.playmodes[i - 1].second)) ++g.drop_balls_after_set_play;
    }
    if (isSetPlayMode(m) && i + 1 < log.playmodes.size()) {
      SetPlayFigures& f = g.set_plays[setPlayKind(m)];
      ++f.count;
      f.total_cycles += end - t;
      f.max_cycles = std::max(f.max_cycles, end - t);
    }
  }
  // Touches in order (bench/common/rcg_touches.h), and the times at which play stopped.
  const std::vector<Touch> touches = pg::bench::touchesOf(log);
  for (const Touch& t : touches) {
    if (t.kick) ++g.team[t.side].kicks;
    if (t.caught) ++g.team[t.side].catches;
  }
  if (!log.shows.empty()) g.last_time = log.shows.back().time;
  std::vector<std::pair<int, bool>> play_stops;  // times at which play stopped (mode left play_on)
  const std::vector<std::string> modes = pg::bench::modeAtShows(log);
  for (std::size_t i = 1; i < modes.size(); ++i)
    if (modes[i - 1] == "play_on" && modes[i] != "play_on") play_stops.emplace_back(log.shows[i].time, true);
  const auto stoppedBetween = [&](int a, int b) {
    return std::any_of(play_stops.begin(), play_stops.end(), [&](const auto& s) { return s.first > a && s.first <= b; });
  };
  for (std::size_t i = 0; i < touches.size(); ++i) {
    const Touch& t = touches[i];
    const bool last = i + 1 == touches.size();
    const Touch* next = last ? nullptr : &touches[i + 1];
    if (next && next->side == t.side && next->unum == t.unum && !stoppedBetween(t.time, next->time)) continue;
    if (!t.kick) continue;  // a possession ending with a catch or tackle is no pass
    TeamFigures& team = g.team[t.side];
    const double kick_speed = std::hypot(t.bvx, t.bvy) / kBallDecay;
    if (isShot(t)) {
      ++team.shots;
      continue;
    }
    const bool ended = !next || stoppedBetween(t.time, next->time);
    if (kick_speed < kDribbleSpeed && (ended || next->side != t.side)) {
      ++team.dribbles;
      continue;
    }
    ++team.passes;
    if (ended) ++team.lost;
    else if (next->side == t.side) ++team.completed;
    else ++team.intercepted;
  }
  return g;
}

double meanCycles(const SetPlayFigures& f) { return f.count > 0 ? static_cast<double>(f.total_cycles) / f.count : 0.0; }

int setPlayMax(const GameFigures& g) {
  int m = 0;
  for (const auto& [k, f] : g.set_plays) m = std::max(m, f.max_cycles);
  return m;
}

void printText(const GameFigures& g, const std::vector<PlayerEnd>& players) {
  std::printf("score %s %d - %d %s\ncycles %d\n", g.left.c_str(), g.team[0].goals, g.team[1].goals, g.right.c_str(),
              g.last_time);
  for (int s = 0; s < 2; ++s) {
    const TeamFigures& t = g.team[s];
    std::printf("%s %s: goals %d kicks %d passes %d completed %d intercepted %d lost %d dribbles_lost_or_out %d "
                "shots %d catches %d back_passes %d free_kick_faults %d\n",
                s == 0 ? "left" : "right", s == 0 ? g.left.c_str() : g.right.c_str(), t.goals, t.kicks, t.passes,
                t.completed, t.intercepted, t.lost, t.dribbles, t.shots, t.catches, t.back_passes, t.free_kick_faults);
  }
  std::printf("mode_cycles");
  for (const auto& [m, c] : g.mode_cycles) std::printf(" %s=%d", m.c_str(), c);
  std::printf("\nset_plays (count mean max cycles until taken)");
  for (const auto& [k, f] : g.set_plays) std::printf(" %s=%d/%.1f/%d", k.c_str(), f.count, meanCycles(f), f.max_cycles);
  std::printf("\ndrop_balls %d (after an untaken set play %d)\n", g.drop_balls, g.drop_balls_after_set_play);
  int bad = 0;
  for (const PlayerEnd& p : players) {
    if ((p.known && p.exit_code != 0) || !p.first_error.empty()) {
      ++bad;
      std::printf("player_problem %s exit %s: %s\n", p.name.c_str(), p.known ? std::to_string(p.exit_code).c_str() : "?",
                  p.first_error.c_str());
    }
  }
  std::printf("players %zu, with an error %d\n", players.size(), bad);
}

void printTsv(const GameFigures& g, const std::vector<PlayerEnd>& players, bool header) {
  if (header)
    std::printf("score_l\tscore_r\tpass_l\tcompl_l\tpass_r\tcompl_r\tshots_l\tshots_r\tplay_on\tset_plays\t"
                "setplay_mean\tsetplay_max\tdrop_balls\tback_pass\tfk_faults\tplayer_errors\n");
  int set_count = 0, set_total = 0;
  for (const auto& [k, f] : g.set_plays) {
    set_count += f.count;
    set_total += f.total_cycles;
  }
  int bad = 0;
  for (const PlayerEnd& p : players) bad += ((p.known && p.exit_code != 0) || !p.first_error.empty()) ? 1 : 0;
  const auto it = g.mode_cycles.find("play_on");
  std::printf("%d\t%d\t%d\t%d\t%d\t%d\t%d\t%d\t%d\t%d\t%.1f\t%d\t%d\t%d\t%d\t%d\n", g.team[0].goals, g.team[1].goals,
              g.team[0].passes, g.team[0].completed, g.team[1].passes, g.team[1].completed, g.team[0].shots,
              g.team[1].shots, it == g.mode_cycles.end() ? 0 : it->second, set_count,
              set_count ? static_cast<double>(set_total) / set_count : 0.0, setPlayMax(g), g.drop_balls,
              g.team[0].back_passes + g.team[1].back_passes, g.team[0].free_kick_faults + g.team[1].free_kick_faults,
              bad);
}

}  // namespace

int main(int argc, char** argv) {
  std::string rcg;
  std::vector<std::string> player_dirs;
  bool tsv = false, header = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--players" && i + 1 < argc) player_dirs.push_back(argv[++i]);
    else if (a == "--tsv") tsv = true;
    else if (a == "--tsv-header") tsv = header = true;
    else if (a == "--help") {
      std::cout << "usage: game_stats GAME.rcg [--players DIR]... [--tsv] [--tsv-header]\n";
      return 0;
    } else if (rcg.empty() && a.rfind("--", 0) != 0) rcg = a;
    else {
      std::cerr << "game_stats: unknown argument " << a << "\n";
      return 2;
    }
  }
  if (rcg.empty()) {
    std::cerr << "usage: game_stats GAME.rcg [--players DIR]... [--tsv] [--tsv-header]\n";
    return 2;
  }
  std::string error;
  const auto log = pg::server::readRcg(rcg, &error);
  if (!log) {
    std::cerr << "game_stats: " << error << "\n";
    return 1;
  }
  std::vector<PlayerEnd> players;
  for (const std::string& d : player_dirs) {
    auto more = readPlayerFolder(d);
    players.insert(players.end(), more.begin(), more.end());
  }
  const GameFigures g = analyse(*log);
  if (tsv) printTsv(g, players, header);
  else printText(g, players);
  return 0;
}
