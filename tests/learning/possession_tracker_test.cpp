// Scripted nearest-player sequences and referee decisions, and the episodes they must produce.
#include "learning/possession_tracker.h"

#include <gtest/gtest.h>

#include <vector>

namespace pg::learning {
namespace {

constexpr NearestToBall U = NearestToBall::Us;
constexpr NearestToBall T = NearestToBall::Them;
constexpr NearestToBall X = NearestToBall::Unknown;

// Feeds observations and collects what they produced.
struct Script {
  PossessionTracker tracker;
  Side side = Side::Left;
  PlayMode mode = PlayMode::PlayOn;
  std::vector<Episode> ended;
  std::vector<Episode> began;

  void at(int cycle, NearestToBall nearest) {
    const auto update = tracker.observe({cycle, nearest, mode, side, std::nullopt});
    if (update.ended) ended.push_back(*update.ended);
    if (update.began) began.push_back(*update.began);
  }
  void cycles(int from, int to, NearestToBall nearest) {
    for (int c = from; c <= to; ++c) at(c, nearest);
  }
  void referee(int cycle, PlayMode m, NearestToBall nearest) {
    mode = m;
    at(cycle, nearest);
  }
};

TEST(PossessionTracker, KeepingNeedsMoreThanFiveConsecutiveCycles) {
  Script s;
  s.cycles(1, 5, U);  // five cycles: not yet
  EXPECT_TRUE(s.began.empty());
  EXPECT_FALSE(s.tracker.keeper());
  s.at(6, U);  // the sixth: Us keeps since cycle 1
  ASSERT_EQ(s.began.size(), 1u);
  EXPECT_EQ(s.began[0].team, Team::Us);
  EXPECT_EQ(s.began[0].begin, 1);
  EXPECT_EQ(s.tracker.keeper(), Team::Us);
  EXPECT_EQ(s.tracker.episodeBegin(), 1);
}

TEST(PossessionTracker, ShortOpponentSpellsDoNotEndTheEpisodeALongOneDoes) {
  Script s;
  s.cycles(1, 20, U);
  s.cycles(21, 25, T);  // five cycles of theirs: a touch, not keeping
  s.cycles(26, 40, U);
  EXPECT_TRUE(s.ended.empty());
  s.cycles(41, 45, T);
  EXPECT_TRUE(s.ended.empty());
  s.at(46, T);  // sixth cycle: they keep since 41, our episode ends at 41
  ASSERT_EQ(s.ended.size(), 1u);
  EXPECT_EQ(s.ended[0].team, Team::Us);
  EXPECT_EQ(s.ended[0].begin, 1);
  EXPECT_EQ(s.ended[0].end, 41);
  EXPECT_EQ(s.ended[0].length(), 40);
  EXPECT_EQ(s.ended[0].reason, EpisodeEnd::OpponentKeeps);
  ASSERT_EQ(s.began.size(), 2u);
  EXPECT_EQ(s.began[1].team, Team::Them);
  EXPECT_EQ(s.began[1].begin, 41);
  // And back: their episode ends when we keep again.
  s.cycles(47, 60, T);
  s.cycles(61, 66, U);
  ASSERT_EQ(s.ended.size(), 2u);
  EXPECT_EQ(s.ended[1].team, Team::Them);
  EXPECT_EQ(s.ended[1].begin, 41);
  EXPECT_EQ(s.ended[1].end, 61);
  EXPECT_EQ(s.began.back().begin, 61);
}

TEST(PossessionTracker, AlternatingShortRunsNeverKeep) {
  Script s;
  for (int c = 1; c <= 200; c += 10) {
    s.cycles(c, c + 4, U);
    s.cycles(c + 5, c + 9, T);
  }
  EXPECT_TRUE(s.began.empty());
  EXPECT_TRUE(s.ended.empty());
}

TEST(PossessionTracker, RefereeAwardToTheOpponentEndsOurEpisode) {
  for (Side side : {Side::Left, Side::Right}) {
    Script s;
    s.side = side;
    s.cycles(1, 30, U);
    s.referee(31, withSide(PlayMode::FreeKickLeft, side), U);  // our free kick: nothing ends
    EXPECT_TRUE(s.ended.empty());
    s.referee(32, PlayMode::PlayOn, U);
    s.referee(40, withSide(PlayMode::KickInLeft, opposite(side)), U);  // their kick-in
    ASSERT_EQ(s.ended.size(), 1u);
    EXPECT_EQ(s.ended[0].end, 40);
    EXPECT_EQ(s.ended[0].length(), 39);
    EXPECT_EQ(s.ended[0].reason, EpisodeEnd::RefereeAward);
    // While their kick-in lasts our player nearest to the ball does not start a new episode.
    s.cycles(41, 60, U);
    EXPECT_EQ(s.began.size(), 1u);
    EXPECT_FALSE(s.tracker.keeper());
    s.referee(61, PlayMode::PlayOn, U);
    s.cycles(62, 66, U);
    ASSERT_EQ(s.began.size(), 2u);
    EXPECT_EQ(s.began[1].begin, 61);
  }
}

TEST(PossessionTracker, DuringOurRestartTheirNearestPlayerDoesNotCount) {
  Script s;
  s.cycles(1, 3, T);
  s.referee(4, PlayMode::GoalKickLeft, T);  // our goal kick; their forward stands nearest
  s.cycles(5, 20, T);
  EXPECT_TRUE(s.began.empty());
  s.cycles(21, 25, U);  // our keeper takes the ball: a run of ours from 21
  s.cycles(26, 28, T);  // still our goal kick: their nearest forward does not break it
  s.referee(29, PlayMode::PlayOn, U);
  ASSERT_EQ(s.began.size(), 1u);
  EXPECT_EQ(s.began[0].team, Team::Us);
  EXPECT_EQ(s.began[0].begin, 21);
}

TEST(PossessionTracker, EveryKindOfAwardToThemEndsIt) {
  for (PlayMode theirs : {PlayMode::KickInRight, PlayMode::FreeKickRight, PlayMode::CornerKickRight,
                          PlayMode::GoalKickRight, PlayMode::KickOffRight, PlayMode::OffsideLeft,
                          PlayMode::FoulChargeLeft, PlayMode::IndirectFreeKickRight}) {
    Script s;  // we are left
    s.cycles(1, 10, U);
    s.referee(11, theirs, U);
    ASSERT_EQ(s.ended.size(), 1u) << toString(theirs);
    EXPECT_EQ(s.ended[0].reason, EpisodeEnd::RefereeAward);
  }
}

TEST(PossessionTracker, GoalsEndTheOpenEpisodeOfEitherTeam) {
  Script s;
  s.cycles(1, 10, U);
  s.referee(11, PlayMode::GoalLeft, U);  // we score
  ASSERT_EQ(s.ended.size(), 1u);
  EXPECT_EQ(s.ended[0].reason, EpisodeEnd::Goal);
  EXPECT_EQ(s.ended[0].length(), 10);
  s.referee(20, PlayMode::KickOffRight, T);
  s.referee(21, PlayMode::PlayOn, T);
  s.cycles(22, 40, T);
  s.referee(41, PlayMode::GoalRight, T);  // they score: their episode ends
  ASSERT_EQ(s.ended.size(), 2u);
  EXPECT_EQ(s.ended[1].team, Team::Them);
  EXPECT_EQ(s.ended[1].reason, EpisodeEnd::Goal);
}

TEST(PossessionTracker, HalfTimeAndTimeOverEndItAndRestartTheRuns) {
  Script s;
  s.cycles(2900, 2999, U);
  s.referee(3000, PlayMode::FirstHalfOver, U);
  ASSERT_EQ(s.ended.size(), 1u);
  EXPECT_EQ(s.ended[0].reason, EpisodeEnd::HalfTime);
  EXPECT_EQ(s.ended[0].begin, 2900);
  EXPECT_EQ(s.ended[0].end, 3000);
  // The run before half time does not carry over: six fresh cycles are needed.
  s.referee(3001, PlayMode::KickOffLeft, U);
  s.cycles(3002, 3005, U);
  EXPECT_EQ(s.began.size(), 1u);
  s.at(3006, U);
  ASSERT_EQ(s.began.size(), 2u);
  EXPECT_EQ(s.began[1].begin, 3001);
  s.cycles(3007, 5999, U);
  s.referee(6000, PlayMode::TimeOver, U);
  ASSERT_EQ(s.ended.size(), 2u);
  EXPECT_EQ(s.ended[1].reason, EpisodeEnd::TimeOver);
  EXPECT_EQ(s.ended[1].length(), 6000 - 3001);
}

TEST(PossessionTracker, HalfTimeAsTheRealServerAnnouncesIt) {
  // rcssserver 19: "half_time" then before_kick_off with the clock stopped at 3000, then kick_off_r.
  Script s;
  s.cycles(2950, 2999, U);
  s.referee(3000, PlayMode::BeforeKickOff, U);
  ASSERT_EQ(s.ended.size(), 1u);
  EXPECT_EQ(s.ended[0].reason, EpisodeEnd::HalfTime);
  EXPECT_EQ(s.ended[0].length(), 50);
  for (int i = 0; i < 100; ++i) s.at(3000, U);  // the break: stoppage cycles
  s.referee(3000, PlayMode::KickOffRight, T);  // still the stopped cycle: does not count
  s.cycles(3001, 3005, T);
  EXPECT_EQ(s.began.size(), 1u);
  s.referee(3006, PlayMode::PlayOn, T);
  ASSERT_EQ(s.began.size(), 2u);
  EXPECT_EQ(s.began[1].team, Team::Them);
  EXPECT_EQ(s.began[1].begin, 3001);
}

TEST(PossessionTracker, StoppageCyclesNeitherCountNorBreakARun) {
  Script s;
  s.cycles(100, 102, U);
  for (int i = 0; i < 20; ++i) s.at(102, i % 2 ? T : U);  // clock stopped at 102
  EXPECT_TRUE(s.began.empty());
  s.cycles(103, 104, U);
  EXPECT_TRUE(s.began.empty());
  s.at(105, U);
  ASSERT_EQ(s.began.size(), 1u);
  EXPECT_EQ(s.began[0].begin, 100);
  // Stoppage inside an open episode: their "nearest" at a stopped clock does not start their run.
  s.cycles(106, 110, T);
  for (int i = 0; i < 10; ++i) s.at(110, T);
  EXPECT_TRUE(s.ended.empty());
  s.at(111, T);
  ASSERT_EQ(s.ended.size(), 1u);
  EXPECT_EQ(s.ended[0].end, 106);
}

TEST(PossessionTracker, UnknownBreaksARunButNotAnOpenEpisode) {
  Script s;
  s.cycles(1, 4, U);
  s.at(5, X);
  s.cycles(6, 10, U);
  EXPECT_TRUE(s.began.empty());
  s.at(11, U);
  ASSERT_EQ(s.began.size(), 1u);
  EXPECT_EQ(s.began[0].begin, 6);
  s.cycles(12, 30, X);
  EXPECT_EQ(s.tracker.keeper(), Team::Us);
  s.cycles(31, 36, T);
  ASSERT_EQ(s.ended.size(), 1u);
  EXPECT_EQ(s.ended[0].end, 31);
}

TEST(PossessionTracker, SkippedObservationsCountAsElapsedCycles) {
  Script s;
  s.at(10, U);
  s.at(15, U);  // observations 10 and 15: six cycles elapsed
  ASSERT_EQ(s.began.size(), 1u);
  EXPECT_EQ(s.began[0].begin, 10);
}

TEST(PossessionTracker, CloseEndsTheOpenEpisode) {
  Script s;
  EXPECT_FALSE(s.tracker.close(5, EpisodeEnd::GameEnd));
  s.cycles(1, 10, U);
  const auto closed = s.tracker.close(12, EpisodeEnd::GameEnd);
  ASSERT_TRUE(closed);
  EXPECT_EQ(closed->length(), 11);
  EXPECT_EQ(closed->reason, EpisodeEnd::GameEnd);
  EXPECT_FALSE(s.tracker.keeper());
}

TEST(NearestToBall, ComparesSelfTeammatesAndOpponents) {
  WorldView view;
  view.self_position = {0, 0};
  view.teammates = {{7, Vec2{10, 0}, 0}};
  view.opponents = {{std::nullopt, Vec2{12, 1}, 0}};
  EXPECT_EQ(nearestToBall(view, std::nullopt), NearestToBall::Unknown);
  EXPECT_EQ(nearestToBall(view, Vec2{1, 0}), NearestToBall::Us);       // self
  EXPECT_EQ(nearestToBall(view, Vec2{10.5, 0}), NearestToBall::Us);    // teammate
  EXPECT_EQ(nearestToBall(view, Vec2{12, 2}), NearestToBall::Them);
  EXPECT_EQ(nearestToBall(view, Vec2{11, 0.5}), NearestToBall::Us);    // exact tie goes to us
}

}  // namespace
}  // namespace pg::learning
