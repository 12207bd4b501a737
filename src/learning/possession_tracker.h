#pragma once
// Who keeps the ball, decided by one player from its own world model (method.md "Possession episodes").
// "Team X keeps the ball": the player nearest to the ball is of team X for more than five consecutive
// cycles. An episode of X begins at the first cycle of that run and ends at the first cycle of the
// opponent's keeping run, or when the referee gives the ball to the opponent, at a goal, at half time
// and at time over.
#include <optional>
#include <span>

#include "common/geom/side.h"
#include "common/protocol/play_mode.h"
#include "learning/world_view.h"

namespace pg::learning {

enum class Team { Us, Them };
enum class NearestToBall { Us, Them, Unknown };  // Us includes the observing player itself

enum class EpisodeEnd { OpponentKeeps, RefereeAward, Goal, HalfTime, TimeOver, GameEnd };

struct Episode {
  Team team = Team::Us;
  int begin = 0;  // first cycle of the keeping run
  int end = 0;    // see EpisodeEnd
  EpisodeEnd reason = EpisodeEnd::OpponentKeeps;
  // Added for the reward rules (reward_rule.h); none of them changes when an episode begins or ends.
  // The ball (own frame) where the team began to keep it, at the first cycle of the keeping run, and
  // where it lost it: at the first cycle of the opponent's run (OpponentKeeps), else in the ending
  // cycle. The last known position when the ball was not known then; nullopt when none ever was, or
  // when the observations carry no ball.
  std::optional<Vec2> ball_at_begin;
  std::optional<Vec2> ball_at_end;
  std::optional<Team> scored_by;  // reason Goal: the team that scored
  int length() const { return end - begin; }  // L
};

// What the agent reports each cycle.
struct PossessionObservation {
  int cycle = 0;  // the player's time; a repeated value (stopped clock) is a stoppage cycle
  NearestToBall nearest = NearestToBall::Unknown;
  PlayMode play_mode = PlayMode::Unknown;
  Side our_side = Side::Left;
  // The ball in the own frame, when the player knows it (only for the episodes' ball fields).
  std::optional<Vec2> ball;
};

// What one observation changed (an episode can end and another begin in the same cycle).
struct PossessionUpdate {
  std::optional<Episode> ended;
  std::optional<Episode> began;  // `end` not yet meaningful
  std::optional<Team> goal;      // a goal was announced in this observation (whether or not it ended
                                 // an episode): the team that scored
};

// The nearest player to `ball` among self, teammates and opponents of the view; Unknown without a
// ball position. Ties go to us (the player can kick when it is as near as any opponent).
NearestToBall nearestToBall(const WorldView& view, const std::optional<Vec2>& ball);

class PossessionTracker {
 public:
  static constexpr int kKeepCycles = 5;  // "more than five consecutive cycles"

  PossessionUpdate observe(const PossessionObservation& observation);
  // Ends an open episode at `cycle` with `reason` (the game ends or the player stops).
  std::optional<Episode> close(int cycle, EpisodeEnd reason);

  std::optional<Team> keeper() const { return keeper_; }
  std::optional<int> episodeBegin() const;
  std::optional<int> lastCycle() const { return last_cycle_; }

 private:
  struct Run {
    Team team;
    int start;
    std::optional<Vec2> ball;  // at `start`
  };
  std::optional<Episode> endOpen(int cycle, EpisodeEnd reason, std::optional<Vec2> ball_at_end);
  PossessionUpdate handlePlayMode(const PossessionObservation& observation);
  PossessionUpdate handleNearest(const PossessionObservation& observation);

  std::optional<Team> keeper_;   // team with an open episode
  int keep_begin_ = 0;
  std::optional<Vec2> keep_begin_ball_;
  std::optional<Vec2> last_ball_;  // the last known ball position (own frame)
  std::optional<Run> run_;       // current run of the same nearest team
  std::optional<int> last_cycle_;
  PlayMode last_mode_ = PlayMode::Unknown;
};

}  // namespace pg::learning
