#include "reference_figures.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>

#include "rcg_touches.h"

namespace pg::reference {
namespace {

namespace bits = pg::server::player_state_bits;
using pg::bench::Touch;

constexpr std::array<double, 5> kQuantiles{0.10, 0.25, 0.50, 0.75, 0.90};
// Bins of the episode length L (cycles): upper bounds, the last one open.
constexpr std::array<int, 6> kLengthBins{10, 20, 50, 100, 200, std::numeric_limits<int>::max()};

std::string percent(double q) { return std::to_string(static_cast<int>(std::lround(q * 100))); }

// "kick_in_l" -> "kick_in"; modes without a side stay as they are.
std::string modeKind(const std::string& mode) {
  if (mode.size() > 2 && (mode.ends_with("_l") || mode.ends_with("_r"))) return mode.substr(0, mode.size() - 2);
  return mode;
}


void addQuantiles(Figures& out, const std::string& name, const std::vector<double>& values) {
  for (double q : kQuantiles) out.emplace_back(name + ".q" + percent(q), quantile(values, q));
}

// Upper bounds of the kick-speed bins (the last one is open).
constexpr std::array<double, 6> kSpeedBins{0.5, 1.0, 1.5, 2.0, 2.5, std::numeric_limits<double>::infinity()};

std::string speedBinName(std::size_t b) {
  const auto one = [](double v) {
    const int tenths = static_cast<int>(std::lround(v * 10));
    return std::to_string(tenths / 10) + "." + std::to_string(tenths % 10);
  };
  const double lo = b == 0 ? 0.0 : kSpeedBins[b - 1];
  return b + 1 < kSpeedBins.size() ? one(lo) + "-" + one(kSpeedBins[b]) : ">" + one(lo);
}

void addSpeeds(Figures& out, const std::string& name, const std::vector<double>& values) {
  double sum = 0;
  for (double v : values) sum += v;
  out.emplace_back(name + ".mean", values.empty() ? std::numeric_limits<double>::quiet_NaN()
                                                  : sum / static_cast<double>(values.size()));
  addQuantiles(out, name, values);
}

// The ball's speed in the record of each step in which at least one kick took place: the speed the
// kick (or kicks) gave it, after that step's movement and decay, as the log shows it. A step in
// which two players kicked is one ball and one value.
std::vector<double> kickSpeeds(const pg::server::RcgLog& log, const std::vector<Touch>& touches) {
  std::vector<double> out;
  std::size_t last_show = log.shows.size();
  for (const Touch& t : touches) {
    if (!t.kick || t.show == last_show) continue;
    last_show = t.show;
    out.push_back(std::hypot(t.bvx, t.bvy));
  }
  return out;
}

}  // namespace

double quantile(std::vector<double> values, double q) {
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(values.begin(), values.end());
  const double at = q * static_cast<double>(values.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(at));
  const std::size_t hi = std::min(lo + 1, values.size() - 1);
  return values[lo] + (at - static_cast<double>(lo)) * (values[hi] - values[lo]);
}

bool isCount(const std::string& name) {
  return !(name.find(".q") != std::string::npos || name.find("mean") != std::string::npos ||
           name.find("share") != std::string::npos);
}

GameSummary summaryOf(const pg::server::RcgLog& log) {
  GameSummary s;
  if (!log.teams.empty()) {
    s.left = log.teams.back().left;
    s.right = log.teams.back().right;
    s.left_goals = log.teams.back().left_score;
    s.right_goals = log.teams.back().right_score;
  }
  if (!log.shows.empty()) s.last_time = log.shows.back().time;
  return s;
}

std::vector<TruthSnapshot> snapshotsOf(const pg::server::RcgLog& log) {
  const std::vector<std::string> modes = pg::bench::modeAtShows(log);
  std::vector<TruthSnapshot> out;
  out.reserve(log.shows.size());
  for (std::size_t i = 0; i < log.shows.size(); ++i) {
    const pg::server::ShowFrame& f = log.shows[i];
    const PlayMode mode = parsePlayMode(modes[i]).value_or(PlayMode::Unknown);
    // rcssserver logs no show and no playmode record while the mode is before_kick_off: at half time
    // the shows skip the cycle of the break and the next record is the kick-off. The players heard
    // before_kick_off in that cycle, so it goes back in.
    const bool kick_off = mode == PlayMode::KickOffLeft || mode == PlayMode::KickOffRight;
    const auto breakMode = [](PlayMode m) {
      return m == PlayMode::BeforeKickOff || m == PlayMode::FirstHalfOver || m == PlayMode::GoalLeft ||
             m == PlayMode::GoalRight;
    };
    if (!out.empty() && kick_off && f.time > out.back().cycle + 1 && !breakMode(out.back().mode)) {
      TruthSnapshot gap = out.back();
      gap.cycle = out.back().cycle + 1;
      gap.mode = PlayMode::BeforeKickOff;
      out.push_back(std::move(gap));
    }
    TruthSnapshot s;
    s.cycle = f.time;
    s.mode = mode;
    s.ball = Vec2(f.bx, f.by);
    for (const pg::server::ShowPlayer& p : f.players) {
      if (p.unum <= 0) continue;  // an empty slot
      (p.side == Side::Left ? s.left : s.right).emplace_back(p.x, p.y);
    }
    out.push_back(std::move(s));
  }
  return out;
}

std::vector<SideEpisode> episodesOf(const pg::server::RcgLog& log) {
  TruthPossession possession;
  for (const TruthSnapshot& s : snapshotsOf(log)) possession.observe(s);
  possession.finish(log.shows.empty() ? 0 : log.shows.back().time);
  return possession.episodes();
}

std::array<int, 2> silentFrom(const pg::server::RcgLog& log, int min_cycles) {
  std::array<int, 2> from{-1, -1};
  std::array<long, 2> last_sum{-1, -1};
  for (const pg::server::ShowFrame& f : log.shows) {
    std::array<long, 2> sum{};
    for (const pg::server::ShowPlayer& p : f.players)
      if (p.unum > 0)
        for (int c : p.counts) sum[p.side == Side::Left ? 0 : 1] += c;
    for (int s = 0; s < 2; ++s) {
      if (sum[s] != last_sum[s]) from[s] = -1;
      else if (from[s] < 0) from[s] = f.time;
      last_sum[s] = sum[s];
    }
  }
  const int end = log.shows.empty() ? 0 : log.shows.back().time;
  for (int s = 0; s < 2; ++s)
    if (from[s] >= 0 && end - from[s] <= min_cycles) from[s] = -1;
  return from;
}

Figures figuresOf(const pg::server::RcgLog& log) {
  Figures out;
  const std::vector<Touch> touches = pg::bench::touchesOf(log);
  const std::vector<std::string> modes = pg::bench::modeAtShows(log);

  // Goals from the play modes; the scorer is the last player who kicked or tackled the ball before
  // the goal (an opponent's touch makes it an own goal; when players of both teams kicked in that
  // last step, the scoring team's player).
  std::array<int, 2> goals{}, back_passes{};
  std::map<std::string, double> scorers;
  for (int n = 1; n <= 11; ++n) scorers["scorer." + std::to_string(n)] = 0;
  scorers["scorer.own_goal"] = 0;
  std::map<std::string, double> mode_changes;
  int changes = 0;
  for (std::size_t i = 0; i < log.playmodes.size(); ++i) {
    const std::string& m = log.playmodes[i].second;
    ++changes;
    mode_changes["mode." + modeKind(m)] += 1;
    if (m == "back_pass_l") ++back_passes[0];
    if (m == "back_pass_r") ++back_passes[1];
    if (m != "goal_l" && m != "goal_r") continue;
    const int side = m == "goal_l" ? 0 : 1;
    ++goals[side];
    const std::size_t at = i < log.playmode_shows.size() ? log.playmode_shows[i] : log.shows.size();
    const Touch* last = nullptr;
    for (const Touch& t : touches)
      if (t.show < at && (t.kick || t.tackle)) last = &t;
    if (!last) continue;
    // Two players of both teams may kick in the same step; then the scoring team's player scored.
    for (const Touch& t : touches)
      if (t.show == last->show && (t.kick || t.tackle) && t.side == side) last = &t;
    if (last->side == side) scorers["scorer." + std::to_string(last->unum)] += 1;
    else scorers["scorer.own_goal"] += 1;
  }
  out.emplace_back("goals", goals[0] + goals[1]);
  out.emplace_back("goals.l", goals[0]);
  out.emplace_back("goals.r", goals[1]);
  out.emplace_back("win.l", goals[0] > goals[1] ? 1 : 0);
  out.emplace_back("win.r", goals[1] > goals[0] ? 1 : 0);
  out.emplace_back("draw", goals[0] == goals[1] ? 1 : 0);
  for (int n = 1; n <= 11; ++n) out.emplace_back("scorer." + std::to_string(n), scorers["scorer." + std::to_string(n)]);
  out.emplace_back("scorer.own_goal", scorers["scorer.own_goal"]);

  std::array<int, 2> kicks{}, catches{}, tackles{};
  for (const Touch& t : touches) {
    kicks[t.side] += t.kick ? 1 : 0;
    catches[t.side] += t.caught ? 1 : 0;
    tackles[t.side] += t.tackle ? 1 : 0;
  }
  // Commands the server took (the last record's counters) and cards (the step that set the bit).
  std::array<int, 2> tackle_commands{}, yellow{}, red{}, kick_faults{}, catch_faults{};
  std::array<std::array<unsigned, 12>, 2> cards{};
  for (const pg::server::ShowFrame& f : log.shows)
    for (const pg::server::ShowPlayer& p : f.players) {
      if (p.unum <= 0 || p.unum > 11) continue;
      const int side = p.side == Side::Left ? 0 : 1;
      kick_faults[side] += (p.state & bits::kKickFault) ? 1 : 0;
      catch_faults[side] += (p.state & bits::kCatchFault) ? 1 : 0;
      const unsigned now = p.state & (bits::kYellowCard | bits::kRedCard);
      const unsigned before = cards[side][p.unum];
      if ((now & bits::kYellowCard) && !(before & bits::kYellowCard)) ++yellow[side];
      if ((now & bits::kRedCard) && !(before & bits::kRedCard)) ++red[side];
      cards[side][p.unum] = now;
    }
  if (!log.shows.empty())
    for (const pg::server::ShowPlayer& p : log.shows.back().players)
      if (p.unum > 0) tackle_commands[p.side == Side::Left ? 0 : 1] += p.counts[8];
  const auto both = [&](const std::string& name, const std::array<int, 2>& v) {
    out.emplace_back(name, v[0] + v[1]);
    out.emplace_back(name + ".l", v[0]);
    out.emplace_back(name + ".r", v[1]);
  };
  both("kicks", kicks);
  both("kick_faults", kick_faults);  // kick commands the server refused (ball out of reach, ...)
  both("catches", catches);
  both("catch_faults", catch_faults);
  both("back_passes", back_passes);  // committed by the side named
  both("tackles", tackles);
  both("tackle_commands", tackle_commands);
  both("yellow_cards", yellow);
  both("red_cards", red);
  // Fouls called (foul_charge_l / foul_push_l: committed by the left team).
  std::array<int, 2> fouls{};
  for (const auto& [time, m] : log.playmodes)
    if (m.rfind("foul_", 0) == 0) ++fouls[m.ends_with("_l") ? 0 : 1];
  both("fouls", fouls);
  out.emplace_back("mode_changes", changes);
  for (const auto& [name, n] : mode_changes) out.emplace_back(name, n);

  // Positions over the cycles of play (the first record of each time in play_on).
  std::array<std::vector<double>, 2> goalie_x;
  std::vector<double> ball_x, ball_speed;
  int play_on_cycles = 0;
  int last_time = -1;
  for (std::size_t i = 0; i < log.shows.size(); ++i) {
    const pg::server::ShowFrame& f = log.shows[i];
    if (f.time == last_time) continue;
    last_time = f.time;
    if (modes[i] != "play_on") continue;
    ++play_on_cycles;
    ball_x.push_back(f.bx);  // the left team's frame (it attacks +x)
    ball_speed.push_back(std::hypot(f.bvx, f.bvy));
    for (const pg::server::ShowPlayer& p : f.players) {
      if (p.unum <= 0 || !(p.state & bits::kGoalie)) continue;
      const bool left = p.side == Side::Left;
      goalie_x[left ? 0 : 1].push_back(left ? p.x : -p.x);  // the goalie's own frame
    }
  }
  out.emplace_back("play_on_cycles", play_on_cycles);
  addQuantiles(out, "goalie_x.l", goalie_x[0]);
  addQuantiles(out, "goalie_x.r", goalie_x[1]);
  addQuantiles(out, "ball_x", ball_x);
  addSpeeds(out, "ball_speed", ball_speed);
  // The ball's speed as kicks leave it: mean, quantiles, and its distribution in bins of 0.5
  // (ball_speed_max is 3) as the share of the game's kick steps in each.
  const std::vector<double> kick_speeds = kickSpeeds(log, touches);
  addSpeeds(out, "kick_speed", kick_speeds);
  for (std::size_t b = 0; b < kSpeedBins.size(); ++b) {
    const double lo = b == 0 ? 0.0 : kSpeedBins[b - 1];
    int in = 0;
    for (double v : kick_speeds) in += (v >= lo && v < kSpeedBins[b]) ? 1 : 0;
    out.emplace_back("kick_speed.share." + speedBinName(b),
                     kick_speeds.empty() ? std::numeric_limits<double>::quiet_NaN()
                                         : in / static_cast<double>(kick_speeds.size()));
  }

  // The paper's possession episodes.
  const std::vector<SideEpisode> episodes = episodesOf(log);
  std::array<int, 2> count{};
  std::array<double, 2> length_sum{};
  std::vector<double> lengths;
  std::array<int, kLengthBins.size()> bins{};
  std::map<learning::EpisodeEnd, int> ends;
  for (const SideEpisode& e : episodes) {
    const int s = e.side == Side::Left ? 0 : 1;
    const int L = e.episode.length();
    ++count[s];
    length_sum[s] += L;
    lengths.push_back(L);
    for (std::size_t b = 0; b < kLengthBins.size(); ++b)
      if (L <= kLengthBins[b]) {
        ++bins[b];
        break;
      }
    ++ends[e.episode.reason];
  }
  both("episodes", count);
  const double n = static_cast<double>(lengths.size());
  const auto mean = [](double sum, int k) { return k > 0 ? sum / k : std::numeric_limits<double>::quiet_NaN(); };
  out.emplace_back("L.mean", mean(length_sum[0] + length_sum[1], count[0] + count[1]));
  out.emplace_back("L.mean.l", mean(length_sum[0], count[0]));
  out.emplace_back("L.mean.r", mean(length_sum[1], count[1]));
  addQuantiles(out, "L", lengths);
  int lower = 0;
  for (std::size_t b = 0; b < kLengthBins.size(); ++b) {
    const std::string range = b + 1 < kLengthBins.size() ? std::to_string(lower + 1) + "-" + std::to_string(kLengthBins[b])
                                                         : ">" + std::to_string(lower);
    out.emplace_back("L.share." + range, n > 0 ? bins[b] / n : std::numeric_limits<double>::quiet_NaN());
    lower = kLengthBins[b];
  }
  const std::array<std::pair<learning::EpisodeEnd, const char*>, 6> reasons{{
      {learning::EpisodeEnd::OpponentKeeps, "opponent_keeps"},
      {learning::EpisodeEnd::RefereeAward, "referee_award"},
      {learning::EpisodeEnd::Goal, "goal"},
      {learning::EpisodeEnd::HalfTime, "half_time"},
      {learning::EpisodeEnd::TimeOver, "time_over"},
      {learning::EpisodeEnd::GameEnd, "game_end"},
  }};
  for (const auto& [reason, name] : reasons) out.emplace_back(std::string("episode_end.") + name, ends[reason]);
  return out;
}

}  // namespace pg::reference
