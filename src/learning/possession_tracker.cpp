#include "learning/possession_tracker.h"

#include <limits>

namespace pg::learning {
namespace {

Team teamOf(NearestToBall nearest) { return nearest == NearestToBall::Us ? Team::Us : Team::Them; }
Team other(Team t) { return t == Team::Us ? Team::Them : Team::Us; }

bool isGoal(PlayMode mode) { return mode == PlayMode::GoalLeft || mode == PlayMode::GoalRight; }

// Choice: with the ball dead between periods or after a goal nobody can begin to keep it.
bool isDeadBall(PlayMode mode) {
  return isGoal(mode) || mode == PlayMode::BeforeKickOff || mode == PlayMode::FirstHalfOver ||
         mode == PlayMode::TimeOver;
}

// An episode of `team` begun at cycle `begin` with the ball at `ball`, not yet ended (end = begin).
// Filled field by field: a brace list naming only some fields leaves the others to their defaults
// just the same, but -Wmissing-field-initializers cannot tell that it was meant.
Episode episodeFrom(Team team, int begin, const std::optional<Vec2>& ball) {
  Episode e;
  e.team = team;
  e.begin = begin;
  e.end = begin;
  e.ball_at_begin = ball;
  return e;
}

}  // namespace

NearestToBall nearestToBall(const WorldView& view, const std::optional<Vec2>& ball) {
  if (!ball) return NearestToBall::Unknown;
  double ours = distance(view.self_position, *ball);
  for (const SeenPlayer& p : view.teammates) ours = std::min(ours, distance(p.position, *ball));
  double theirs = std::numeric_limits<double>::infinity();
  for (const SeenPlayer& p : view.opponents) theirs = std::min(theirs, distance(p.position, *ball));
  return ours <= theirs ? NearestToBall::Us : NearestToBall::Them;
}

std::optional<int> PossessionTracker::episodeBegin() const {
  if (!keeper_) return std::nullopt;
  return keep_begin_;
}

std::optional<Episode> PossessionTracker::endOpen(int cycle, EpisodeEnd reason, std::optional<Vec2> ball_at_end) {
  if (!keeper_) return std::nullopt;
  Episode e = episodeFrom(*keeper_, keep_begin_, keep_begin_ball_);
  e.end = cycle;
  e.reason = reason;
  e.ball_at_end = ball_at_end;
  keeper_.reset();
  return e;
}

std::optional<Episode> PossessionTracker::close(int cycle, EpisodeEnd reason) {
  run_.reset();
  return endOpen(cycle, reason, last_ball_);
}

PossessionUpdate PossessionTracker::observe(const PossessionObservation& observation) {
  if (observation.ball) last_ball_ = observation.ball;
  PossessionUpdate update = handlePlayMode(observation);
  PossessionUpdate nearest = handleNearest(observation);
  if (!update.ended) update.ended = nearest.ended;
  update.began = nearest.began;
  return update;
}

// Referee decisions end an episode in the cycle in which the mode changes (an edge); while a restart
// given to one team lasts, the other team's runs do not count (see handleNearest). Choice: a goal
// of either side ends whichever episode is open (the ball is dead and the other side kicks off), as
// do half time (first_half_over or before_kick_off) and time over; all of them restart the runs.
PossessionUpdate PossessionTracker::handlePlayMode(const PossessionObservation& observation) {
  PossessionUpdate update;
  const PlayMode mode = observation.play_mode;
  if (mode == last_mode_) return update;
  last_mode_ = mode;
  const int cycle = observation.cycle;
  // rcssserver 19 announces half time as the message "half_time" followed by before_kick_off (the
  // first_half_over mode is not sent), so any change to before_kick_off is a period break too.
  if (isDeadBall(mode)) {
    const EpisodeEnd reason = isGoal(mode)                   ? EpisodeEnd::Goal
                              : mode == PlayMode::TimeOver ? EpisodeEnd::TimeOver
                                                           : EpisodeEnd::HalfTime;
    update.ended = close(cycle, reason);
    if (isGoal(mode)) {
      const Side scorer = mode == PlayMode::GoalLeft ? Side::Left : Side::Right;
      update.goal = scorer == observation.our_side ? Team::Us : Team::Them;
      if (update.ended) update.ended->scored_by = update.goal;
    }
    return update;
  }
  for (Team team : {Team::Us, Team::Them}) {
    const Side opponent_side = team == Team::Us ? opposite(observation.our_side) : observation.our_side;
    if (!ballAwardedTo(mode, opponent_side)) continue;
    if (keeper_ == team) update.ended = endOpen(cycle, EpisodeEnd::RefereeAward, last_ball_);
    if (run_ && run_->team == team) run_.reset();  // the ball is no longer this team's to keep
  }
  return update;
}

// A repeated (or older) cycle is a stoppage: the clock did not move, so it neither counts towards a
// run nor breaks one. An Unknown nearest player breaks the current run (consecutiveness cannot be
// vouched for) but leaves an open episode open. The run length is measured in elapsed cycles, so a
// skipped observation does not shorten it.
PossessionUpdate PossessionTracker::handleNearest(const PossessionObservation& observation) {
  PossessionUpdate update;
  const int cycle = observation.cycle;
  if (last_cycle_ && cycle <= *last_cycle_) return update;
  last_cycle_ = cycle;
  if (observation.nearest == NearestToBall::Unknown) {
    run_.reset();
    return update;
  }
  if (isDeadBall(observation.play_mode)) {
    run_.reset();
    return update;
  }
  const Team team = teamOf(observation.nearest);
  // Choice: during a restart awarded to the other team the ball is theirs, so a player of this team
  // standing nearest to it neither begins a run of this team nor breaks the other team's run.
  const Side other_side = team == Team::Us ? opposite(observation.our_side) : observation.our_side;
  if (ballAwardedTo(observation.play_mode, other_side)) return update;
  if (!run_ || run_->team != team) run_ = Run{team, cycle, last_ball_};
  // Cycles start..cycle are cycle - start + 1 consecutive cycles; "more than five" means >= 6.
  if (keeper_ != team && cycle - run_->start >= kKeepCycles) {
    if (keeper_ == other(team)) update.ended = endOpen(run_->start, EpisodeEnd::OpponentKeeps, run_->ball);
    keeper_ = team;
    keep_begin_ = run_->start;
    keep_begin_ball_ = run_->ball;
    update.began = episodeFrom(team, run_->start, run_->ball);
  }
  return update;
}

}  // namespace pg::learning
