// The reference comparison's figures (bench/reference): on rcssserver 19's recorded agent2d game
// (tests/data/rcssserver-19/agent2d-600-cycles.rcg), on hand-made cycles for the possession episodes,
// and the statistics over games against values worked out by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "over_games.h"
#include "rcg_touches.h"
#include "reference_figures.h"
#include "truth_possession.h"

namespace pg::reference {
namespace {

const std::string kAgent2dRcg = std::string(PASSGRAD_TEST_DATA_DIR) + "/rcssserver-19/agent2d-600-cycles.rcg";

std::map<std::string, double> asMap(const Figures& f) { return {f.begin(), f.end()}; }

server::RcgLog agent2d() {
  std::string error;
  auto log = server::readRcg(kAgent2dRcg, &error);
  EXPECT_TRUE(log) << error;
  return log ? *log : server::RcgLog{};
}

// The expected values were counted from the file's text by a separate script: the state masks of
// the show records (kick 0x2, catch 0x10, tackle 0x1000 without 0x2000 when it first appears) and
// the playmode lines.
TEST(ReferenceFigures, Agent2dGameFromRcssserver19) {
  const auto f = asMap(figuresOf(agent2d()));
  EXPECT_EQ(f.at("goals"), 1);
  EXPECT_EQ(f.at("goals.r"), 1);
  EXPECT_EQ(f.at("win.r"), 1);
  EXPECT_EQ(f.at("scorer.11"), 1);  // right 11 kicked last before goal_r at 206
  EXPECT_EQ(f.at("scorer.own_goal"), 0);
  EXPECT_EQ(f.at("kicks.l"), 40);
  EXPECT_EQ(f.at("kicks.r"), 72);
  EXPECT_EQ(f.at("catches.l"), 0);
  EXPECT_EQ(f.at("catches.r"), 1);
  EXPECT_EQ(f.at("tackles.l"), 3);
  EXPECT_EQ(f.at("tackles.r"), 0);
  EXPECT_EQ(f.at("back_passes"), 0);
  // kick_off_l, play_on, kick_in_r, play_on, goal_r, kick_off_l, play_on, kick_off_r, play_on,
  // free_kick_r, play_on, time_over.
  EXPECT_EQ(f.at("mode_changes"), 12);
  EXPECT_EQ(f.at("mode.play_on"), 5);
  EXPECT_EQ(f.at("mode.kick_off"), 3);
  EXPECT_EQ(f.at("mode.kick_in"), 1);
  EXPECT_EQ(f.at("mode.free_kick"), 1);
  EXPECT_EQ(f.at("mode.goal"), 1);
  EXPECT_EQ(f.at("play_on_cycles"), 407);
  EXPECT_NEAR(f.at("ball_x.q50"), -0.0457, 1e-9);
  EXPECT_NEAR(f.at("goalie_x.l.q50"), -49.3476, 1e-9);
  EXPECT_NEAR(f.at("goalie_x.r.q50"), -49.4105, 1e-9);  // the right goalie's own frame
}

TEST(ReferenceFigures, Agent2dEpisodesFollowTheTrackersRules) {
  const server::RcgLog log = agent2d();
  const auto episodes = episodesOf(log);
  ASSERT_GT(episodes.size(), 4u);
  const auto f = asMap(figuresOf(log));
  EXPECT_EQ(f.at("episodes"), static_cast<double>(episodes.size()));
  // One side's episodes never overlap; every one begins at or after the kick-off; the goal at 206
  // ends whichever episode was open, and time over (600) the last ones.
  std::map<Side, int> last_end{{Side::Left, 0}, {Side::Right, 0}};
  int goal_ends = 0, time_over_ends = 0;
  for (const SideEpisode& e : episodes) {
    EXPECT_GE(e.episode.begin, 1);
    EXPECT_GE(e.episode.end, e.episode.begin);
    EXPECT_GE(e.episode.begin, last_end[e.side]);
    last_end[e.side] = e.episode.end;
    if (e.episode.reason == learning::EpisodeEnd::Goal) {
      ++goal_ends;
      EXPECT_EQ(e.episode.end, 206);
    }
    if (e.episode.reason == learning::EpisodeEnd::TimeOver) {
      ++time_over_ends;
      EXPECT_EQ(e.episode.end, 600);
    }
  }
  EXPECT_EQ(goal_ends, 1);
  EXPECT_GE(time_over_ends, 1);
  EXPECT_EQ(f.at("episode_end.goal"), 1);
}

TEST(ReferenceFigures, ModeAtShowsKeepsTheFileOrder) {
  const server::RcgLog log = agent2d();
  const auto modes = bench::modeAtShows(log);
  ASSERT_EQ(modes.size(), log.shows.size());
  EXPECT_EQ(modes.front(), "kick_off_l");
  EXPECT_EQ(modes.back(), "time_over");
  // The first record of time 206 comes after the goal_r record.
  for (std::size_t i = 0; i < log.shows.size(); ++i)
    if (log.shows[i].time == 206) {
      EXPECT_EQ(modes[i], "goal_r");
      break;
    }
}

TruthSnapshot at(int cycle, Vec2 ball, Vec2 left, Vec2 right, PlayMode mode = PlayMode::PlayOn) {
  return TruthSnapshot{cycle, mode, ball, {left}, {right}};
}

// Left nearest for cycles 1..8, right for 9..20: left keeps from 1 (six cycles by 6), right from
// 9 (by 14), so the left episode is 1..9 (L = 8); the right one ends at time over.
TEST(TruthPossession, EpisodesFromHandMadeCycles) {
  TruthPossession p;
  for (int c = 1; c <= 8; ++c) p.observe(at(c, Vec2(0, 0), Vec2(1, 0), Vec2(5, 0)));
  for (int c = 9; c <= 20; ++c) p.observe(at(c, Vec2(0, 0), Vec2(5, 0), Vec2(-1, 0)));
  p.observe(at(21, Vec2(0, 0), Vec2(5, 0), Vec2(-1, 0), PlayMode::TimeOver));
  ASSERT_EQ(p.episodes().size(), 2u);
  EXPECT_EQ(p.episodes()[0].side, Side::Left);
  EXPECT_EQ(p.episodes()[0].episode.begin, 1);
  EXPECT_EQ(p.episodes()[0].episode.end, 9);
  EXPECT_EQ(p.episodes()[0].episode.reason, learning::EpisodeEnd::OpponentKeeps);
  EXPECT_EQ(p.episodes()[1].side, Side::Right);
  EXPECT_EQ(p.episodes()[1].episode.begin, 9);
  EXPECT_EQ(p.episodes()[1].episode.end, 21);
  EXPECT_EQ(p.episodes()[1].episode.reason, learning::EpisodeEnd::TimeOver);
}

// Five cycles nearest are not enough ("more than five"); a repeated time (stopped clock) does not count.
TEST(TruthPossession, FiveCyclesOrRepeatedTimesKeepNothing) {
  TruthPossession p;
  for (int c = 1; c <= 5; ++c) p.observe(at(c, Vec2(0, 0), Vec2(1, 0), Vec2(5, 0)));
  for (int k = 0; k < 5; ++k) p.observe(at(5, Vec2(0, 0), Vec2(1, 0), Vec2(5, 0)));
  p.observe(at(6, Vec2(0, 0), Vec2(5, 0), Vec2(1, 0)));  // right nearest at 6
  p.finish(6);
  EXPECT_TRUE(p.episodes().empty());
}

// The observation of the right side is in its own frame, but nearness does not depend on it.
TEST(TruthPossession, ObservationSeesTheTrueNearestPlayer) {
  const TruthSnapshot s{7, PlayMode::PlayOn, Vec2(10, 3), {Vec2(-20, 0), Vec2(9, 3)}, {Vec2(12, 3)}};
  EXPECT_EQ(observationFor(s, Side::Left).nearest, learning::NearestToBall::Us);
  EXPECT_EQ(observationFor(s, Side::Right).nearest, learning::NearestToBall::Them);
  EXPECT_EQ(observationFor(s, Side::Right).cycle, 7);
  EXPECT_EQ(observationFor(s, Side::Right).our_side, Side::Right);
}

TEST(OverGames, StudentTIntervalOfTheMean) {
  const Sample s = sampleOf({1, 2, 3, 4, 5, std::nan("")});
  EXPECT_EQ(s.n, 5);
  EXPECT_DOUBLE_EQ(s.mean, 3.0);
  EXPECT_NEAR(s.sd, std::sqrt(2.5), 1e-12);
  // t(0.975, 4) = 2.776445; half width 2.776445 * sqrt(2.5) / sqrt(5) = 1.963243.
  EXPECT_NEAR(s.low, 3.0 - 1.963243, 1e-5);
  EXPECT_NEAR(s.high, 3.0 + 1.963243, 1e-5);
}

TEST(OverGames, WelchTest) {
  // (2, 4, 6, 8, 10) against (1, ..., 5): t = 3 / sqrt(2.5), df = 6.25 / 1.0625, p = 0.107531
  // (two-sided, by numerical integration of the t density).
  const WelchTest w = welch(sampleOf({2, 4, 6, 8, 10}), sampleOf({1, 2, 3, 4, 5}));
  EXPECT_NEAR(w.t, 1.8973666, 1e-6);
  EXPECT_NEAR(w.df, 5.8823529, 1e-6);
  EXPECT_NEAR(w.p, 0.1075312, 1e-5);
  EXPECT_DOUBLE_EQ(welch(sampleOf({3, 3}), sampleOf({3, 3})).p, 1.0);
}

TEST(OverGames, QuantileInterpolates) {
  EXPECT_DOUBLE_EQ(quantile({4, 1, 3, 2}, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(quantile({4, 1, 3, 2}, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(quantile({4, 1, 3, 2}, 1.0), 4.0);
  EXPECT_TRUE(std::isnan(quantile({}, 0.5)));
}

}  // namespace
}  // namespace pg::reference

namespace pg::reference {
namespace {

// rcssserver marks every kick (catch) command it took, and a failed one also with the fault bit.
TEST(ReferenceFigures, FailedKicksAndCatchesAreNoTouches) {
  namespace bits = server::player_state_bits;
  server::RcgLog log;
  log.version = 5;
  const unsigned states[] = {bits::kKick, bits::kKick | bits::kKickFault, bits::kGoalie | bits::kCatch,
                             bits::kGoalie | bits::kCatch | bits::kCatchFault};
  for (int t = 1; t <= 4; ++t) {
    server::ShowFrame f;
    f.time = t;
    f.players[0].side = Side::Left;
    f.players[0].unum = 1;
    f.players[0].state = states[t - 1];
    log.shows.push_back(f);
  }
  const auto touches = bench::touchesOf(log);
  ASSERT_EQ(touches.size(), 2u);
  EXPECT_TRUE(touches[0].kick);
  EXPECT_EQ(touches[0].time, 1);
  EXPECT_TRUE(touches[1].caught);
  EXPECT_EQ(touches[1].time, 3);
  const auto f = asMap(figuresOf(log));
  EXPECT_EQ(f.at("kicks.l"), 1);
  EXPECT_EQ(f.at("kick_faults.l"), 1);
  EXPECT_EQ(f.at("catches.l"), 1);
  EXPECT_EQ(f.at("catch_faults.l"), 1);
}

}  // namespace
}  // namespace pg::reference

namespace pg::reference {
namespace {

TEST(ReferenceFigures, ATeamThatStoppedSendingCommandsIsFound) {
  server::RcgLog log;
  log.version = 5;
  for (int t = 1; t <= 400; ++t) {
    server::ShowFrame f;
    f.time = t;
    f.players[0].side = Side::Left;
    f.players[0].unum = 1;
    f.players[0].counts[1] = t;  // the left player dashes every cycle
    f.players[1].side = Side::Right;
    f.players[1].unum = 1;
    f.players[1].counts[1] = std::min(t, 150);  // the right one stops at 150
    log.shows.push_back(f);
  }
  EXPECT_EQ(silentFrom(log), (std::array<int, 2>{-1, 151}));
  EXPECT_EQ(silentFrom(log, 300), (std::array<int, 2>{-1, -1}));  // 249 silent cycles are allowed then
  EXPECT_EQ(silentFrom(agent2d()), (std::array<int, 2>{-1, -1}));
}

}  // namespace
}  // namespace pg::reference

namespace pg::reference {
namespace {

// The ball's speed over the cycles of play and as kicks leave it, on rcssserver 19's agent2d game.
// The expected values were computed from the file's text by a separate script: |(vx, vy)| of the
// ball of the first record of each time in play_on (407 values), and of every record in which a
// player's state has the kick bit without the kick fault bit (108 records: 4 of the 112 kicks were
// made by two players in the same step); quantiles by linear interpolation.
TEST(ReferenceFigures, Agent2dBallAndKickSpeeds) {
  const auto f = asMap(figuresOf(agent2d()));
  EXPECT_NEAR(f.at("ball_speed.mean"), 0.8754641215, 1e-8);
  EXPECT_NEAR(f.at("ball_speed.q10"), 0.4156892628, 1e-8);
  EXPECT_NEAR(f.at("ball_speed.q50"), 0.6641649193, 1e-8);
  EXPECT_NEAR(f.at("ball_speed.q90"), 1.949977833, 1e-8);
  EXPECT_NEAR(f.at("kick_speed.mean"), 0.7903341614, 1e-8);
  EXPECT_NEAR(f.at("kick_speed.q25"), 0.516886532, 1e-8);
  EXPECT_NEAR(f.at("kick_speed.q50"), 0.6801536222, 1e-8);
  EXPECT_NEAR(f.at("kick_speed.q75"), 0.8064070867, 1e-8);
  // 27, 64, 7, 2, 4 and 4 of the 108 kick steps in the bins of 0.5 up to 2.5 and above.
  EXPECT_NEAR(f.at("kick_speed.share.0.0-0.5"), 27.0 / 108, 1e-12);
  EXPECT_NEAR(f.at("kick_speed.share.0.5-1.0"), 64.0 / 108, 1e-12);
  EXPECT_NEAR(f.at("kick_speed.share.1.0-1.5"), 7.0 / 108, 1e-12);
  EXPECT_NEAR(f.at("kick_speed.share.1.5-2.0"), 2.0 / 108, 1e-12);
  EXPECT_NEAR(f.at("kick_speed.share.2.0-2.5"), 4.0 / 108, 1e-12);
  EXPECT_NEAR(f.at("kick_speed.share.>2.5"), 4.0 / 108, 1e-12);
  EXPECT_EQ(f.at("fouls"), 0);
  EXPECT_EQ(f.at("yellow_cards"), 0);
}

// Fouls by the side that committed them, cards once per player (rcssserver keeps the card bit in
// every later record), and one kick speed for a step in which two players kicked.
TEST(ReferenceFigures, FoulsCardsAndKickSpeedsOfHandMadeRecords) {
  namespace bits = server::player_state_bits;
  server::RcgLog log;
  log.version = 5;
  const auto frame = [](int t, double bvx, double bvy) {
    server::ShowFrame f;
    f.time = t;
    f.bvx = bvx;
    f.bvy = bvy;
    f.players[0].side = Side::Left;
    f.players[0].unum = 2;
    f.players[1].side = Side::Right;
    f.players[1].unum = 5;
    return f;
  };
  log.playmodes = {{1, "play_on"}, {3, "foul_charge_l"}, {4, "free_kick_r"}, {5, "play_on"},
                   {6, "foul_push_r"}};
  log.playmode_shows = {0, 2, 3, 4, 5};
  auto f1 = frame(1, 0.3, 0.4);  // left 2 and right 5 kick in the same step: speed 0.5
  f1.players[0].state = bits::kKick;
  f1.players[1].state = bits::kKick;
  auto f2 = frame(2, 0.0, 0.0);
  auto f3 = frame(3, 0.0, 0.0);  // left 2 tackled and got a yellow card
  f3.players[0].state = bits::kYellowCard;
  auto f4 = frame(4, 0.0, 0.0);
  f4.players[0].state = bits::kYellowCard;
  auto f5 = frame(5, 1.2, -1.6);  // right 5 kicks the free kick: speed 2.0
  f5.players[0].state = bits::kYellowCard;
  f5.players[1].state = bits::kKick;
  auto f6 = frame(6, 0.0, 0.0);
  f6.players[0].state = bits::kYellowCard | bits::kRedCard;
  log.shows = {f1, f2, f3, f4, f5, f6};
  const auto f = asMap(figuresOf(log));
  EXPECT_EQ(f.at("fouls"), 2);
  EXPECT_EQ(f.at("fouls.l"), 1);
  EXPECT_EQ(f.at("fouls.r"), 1);
  EXPECT_EQ(f.at("mode.foul_charge"), 1);
  EXPECT_EQ(f.at("mode.foul_push"), 1);
  EXPECT_EQ(f.at("yellow_cards.l"), 1);
  EXPECT_EQ(f.at("red_cards.l"), 1);
  EXPECT_EQ(f.at("yellow_cards.r"), 0);
  EXPECT_EQ(f.at("kicks"), 3);
  EXPECT_DOUBLE_EQ(f.at("kick_speed.mean"), 1.25);  // (0.5 + 2.0) / 2: two kick steps
  EXPECT_DOUBLE_EQ(f.at("kick_speed.share.0.5-1.0"), 0.5);
  EXPECT_DOUBLE_EQ(f.at("kick_speed.share.2.0-2.5"), 0.5);
  EXPECT_DOUBLE_EQ(f.at("kick_speed.share.0.0-0.5"), 0.0);
  // Cycles 1, 2 and 5 are play_on: speeds 0.5, 0 and 2.
  EXPECT_NEAR(f.at("ball_speed.mean"), 2.5 / 3, 1e-12);
}

}  // namespace
}  // namespace pg::reference
