// Applying a see: localise, then place the ball and the players from their relative polar coordinates,
// and forget what should have been seen but was not.
#include <algorithm>
#include <cmath>
#include <optional>

#include "worldmodel/localisation.h"
#include "worldmodel/world_model.h"

namespace pg {
namespace {

// Whether a point is well inside the view cone and close enough that it would have been reported.
bool shouldBeVisible(const Vec2& self_pos, AngleDeg head, ViewWidth width, const Vec2& p, double max_dist) {
  const Vec2 d = p - self_pos;
  const double dist = d.norm();
  if (dist > max_dist) return false;
  if (dist < 2.5) return true;  // within visible_distance everything shows, at least anonymously
  return angleBetween(directionOf(d), head) < viewAngleDeg(width) * 0.5 - 5.0;
}

}  // namespace

void WorldModel::applySee(const VisualObservation& see) {
  localise(see);
  see_shows_kicker_ = std::any_of(see.players.begin(), see.players.end(),
                                  [](const SeenPlayer& p) { return p.kicked || p.tackling; });
  bool ball_moved = false;
  if (see.ball) {
    ball_moved = updateBallFromSee(*see.ball, see.time);
  } else if (ball_.everSeen() &&
             shouldBeVisible(self_.pos, self_.head(), self_.view_width, ball_.pos, 30.0)) {
    ball_.last_seen_cycle = see.time - static_cast<int>(kConfidenceHorizon);  // not where we thought
  }
  updatePlayersFromSee(see);
  if (see.ball) noteBallTouches(see, ball_moved);
}

// Someone else touched the ball: a k/t-flagged player near it, the nearest player when the ball's
// motion changed unexpectedly, or a player of one team alone at the ball (it is about to kick or has
// just kicked; far sights are seldom and coarse, so the reach grows with the distance from us). Our
// own kicks come from the kick counter (applyBodySense).
void WorldModel::noteBallTouches(const VisualObservation& see, bool ball_motion_changed) {
  const double kick_reach = self_.type.kickableArea(sp_) + 0.6;  // a kick last cycle, then one ball step
  const double reach = kick_reach + 0.04 * (ball_.pos - self_.pos).norm();
  const Player* flagged = nullptr;
  const Player* nearest = nullptr;
  const Player* nearest_theirs = nullptr;
  double flagged_dist = kick_reach, nearest_dist = std::max(2.0, reach), theirs_dist = reach;
  for (const Player& p : players_) {
    if (p.last_seen_cycle != see.time || p.team == TeamRelation::Unknown) continue;
    const double d = (p.pos - ball_.pos).norm();
    if ((p.kicked || p.tackling) && d < flagged_dist) {
      flagged_dist = d;
      flagged = &p;
    }
    if (d < nearest_dist) {
      nearest_dist = d;
      nearest = &p;
    }
    if (p.team == TeamRelation::Theirs && d < theirs_dist) {
      theirs_dist = d;
      nearest_theirs = &p;
    }
  }
  const bool own_kick_just_now = last_touch_.by_self && last_touch_.cycle >= see.time - 1;
  // Our own kick and a kick heard of are exact. A k flag also shows a kick that missed the ball, and
  // a fast ball passes players without touching them: over an exact kick, a sight counts only when
  // the ball changed course, or when a slow ball has been left near a player for a while.
  const bool exact = last_touch_.heard || last_touch_.by_self;
  const bool slow_and_old = ball_.vel.norm() < 0.3 && last_touch_.cycle < see.time - 10;
  const Player* toucher = nullptr;
  if (flagged && (!exact || ball_motion_changed)) toucher = flagged;
  if (!toucher && ball_motion_changed && !own_kick_just_now) toucher = nearest;
  // At the ball without a kick seen: an opponent there wins (a contested ball is no back pass).
  if (!toucher && nearest && nearest_dist < reach && (!exact || slow_and_old))
    toucher = nearest_theirs ? nearest_theirs : nearest;
  if (toucher == nullptr) return;
  // The motion change right after an exact kick is that kick's.
  if (toucher != flagged && exact && last_touch_.cycle >= see.time - 3) return;
  last_touch_ = {toucher->team, false, toucher->unum, see.time - 1};
}

void WorldModel::localise(const VisualObservation& see) {
  const auto pose = estimatePose(see, frame(), self_.head());
  if (!pose) return;
  // One flag alone (with the predicted head) is weaker than a good prediction.
  if (pose->flags_used < 2 && see.lines.empty() && pose->pos_error > self_.pos_error) return;
  self_.pos = pose->pos;
  self_.body = pose->head - self_.neck;
  self_.pos_error = pose->pos_error;
  self_.body_error = pose->head_error + 1.0;  // + the truncation of head_angle
  self_.last_seen_cycle = see.time;
  self_.last_seen_step = step_;
  self_.pose_seen_cycle = see.time;
}

// The ball's distance is rounded in log space with step 0.1 (about +-5 % of the distance), so one see
// can be 0.4 m off at 9 m, and for a resting ball the same error repeats. When the new sight agrees with
// the prediction from the last one, the two are blended by their variances (a scalar Kalman step, per
// axis alike); a sight that disagrees (someone kicked the ball) replaces the estimate.
bool WorldModel::updateBallFromSee(const SeenBall& seen, int time) {
  if (seen.dist < 0.0) return false;
  const AngleDeg head = self_.head();
  const Vec2 rel = polar(seen.dist, head + AngleDeg(seen.dir));
  const Vec2 measured = self_.pos + rel;
  const double measure_sigma = 0.03 * seen.dist + 0.03;
  const bool recent = ball_.everSeen() && step_ - ball_.last_seen_step <= 3 && ball_.last_seen_step >= 0;

  std::optional<Vec2> seen_vel;
  if (seen.dist_chg && seen.dir_chg) {
    seen_vel = seenToVelocity(self_.vel, head, seen.dist, seen.dir, *seen.dist_chg, *seen.dir_chg);
  } else if (recent && time - ball_.vel_seen_cycle > 3 && step_ > ball_.last_seen_step) {
    // No motion info (far ball): estimate from two positions, decayed to now.
    const int gap = static_cast<int>(step_ - ball_.last_seen_step);
    const double travelled = (1.0 - std::pow(sp_.ball_decay, gap)) / (1.0 - sp_.ball_decay);
    // ball_.pos was predicted from the velocity at the last sight, which has decayed since.
    const Vec2 last_vel = ball_.vel / std::pow(sp_.ball_decay, gap);
    const Vec2 first_vel = (measured - ball_.pos + last_vel * travelled) / travelled;
    ball_.vel = first_vel * std::pow(sp_.ball_decay, gap);
  }

  const double predicted_sigma = ball_.pos_error;
  const double innovation = (measured - ball_.pos).norm();
  const double gate = 3.0 * std::hypot(predicted_sigma, measure_sigma) + 0.2;
  // DISTCHG is rounded to 2 % of the distance per cycle: a velocity change beyond that means a kick.
  const bool velocity_agrees = !seen_vel || (*seen_vel - ball_.vel).norm() < 0.03 * seen.dist + 0.1;
  // A player flagged as kicking (k) or tackling (t) in this see may have just moved the ball.
  const bool agrees = innovation < gate && velocity_agrees;
  if (recent && agrees && !see_shows_kicker_) {
    const double gain = predicted_sigma * predicted_sigma /
                        (predicted_sigma * predicted_sigma + measure_sigma * measure_sigma);
    ball_.pos += gain * (measured - ball_.pos);
    ball_.pos_error = std::sqrt(1.0 - gain) * predicted_sigma;
    if (seen_vel) ball_.vel = *seen_vel;
  } else {
    ball_.pos = measured;
    ball_.pos_error = measure_sigma + self_.pos_error;
    if (seen_vel) ball_.vel = *seen_vel;
  }
  if (seen_vel) ball_.vel_seen_cycle = time;
  ball_.rel_pos = ball_.pos - self_.pos;
  ball_.seen_dist = seen.dist;
  ball_.last_seen_cycle = time;
  ball_.last_seen_step = step_;
  if (!objectsMove()) ball_.vel = Vec2::Zero();
  return recent && !agrees;
}

}  // namespace pg
