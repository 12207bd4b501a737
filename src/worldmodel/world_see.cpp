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
  if (see.ball) {
    updateBallFromSee(*see.ball, see.time);
  } else if (ball_.everSeen() &&
             shouldBeVisible(self_.pos, self_.head(), self_.view_width, ball_.pos, 30.0)) {
    ball_.last_seen_cycle = see.time - static_cast<int>(kConfidenceHorizon);  // not where we thought
  }
  updatePlayersFromSee(see);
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
void WorldModel::updateBallFromSee(const SeenBall& seen, int time) {
  if (seen.dist < 0.0) return;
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
  if (recent && innovation < gate && velocity_agrees) {
    const double gain = predicted_sigma * predicted_sigma /
                        (predicted_sigma * predicted_sigma + measure_sigma * measure_sigma);
    ball_.pos += gain * (measured - ball_.pos);
    ball_.pos_error = std::sqrt(1.0 - gain) * predicted_sigma;
    if (seen_vel) ball_.vel = 0.5 * (ball_.vel + *seen_vel);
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
}

void WorldModel::updatePlayersFromSee(const VisualObservation& see) {
  const AngleDeg head = self_.head();
  const int now = see.time;
  std::vector<bool> matched(players_.size(), false);

  for (const SeenPlayer& seen : see.players) {
    if (seen.dist < 0.0) continue;
    TeamRelation team = TeamRelation::Unknown;
    if (!seen.team.empty()) team = seen.team == team_name_ ? TeamRelation::Ours : TeamRelation::Theirs;
    if (team == TeamRelation::Ours && seen.unum == self_.unum) continue;
    const Vec2 pos = self_.pos + polar(seen.dist, head + AngleDeg(seen.dir));

    // 1. same team and number; 2. nearest compatible entry within the distance it could have moved.
    int best = -1;
    if (seen.unum > 0) {
      for (std::size_t i = 0; i < players_.size(); ++i)
        if (players_[i].team == team && players_[i].unum == seen.unum) best = static_cast<int>(i);
    }
    if (best < 0) {
      double best_dist = 1e9;
      for (std::size_t i = 0; i < players_.size(); ++i) {
        const Player& p = players_[i];
        if (matched[i]) continue;
        if (team != TeamRelation::Unknown && p.team != TeamRelation::Unknown && p.team != team) continue;
        if (seen.unum > 0 && p.unum > 0) continue;  // a different known number
        // Steps, not cycles: objects also move while the time stands still (offences, goals).
        const double since = static_cast<double>(std::max(step_ - p.last_seen_step, 1L));
        // Players may be placed anywhere by (move) before kick-off and after a goal: no distance gate then.
        const double gate = canMove() ? 1e9 : 1.0 + 1.1 * since + 0.05 * seen.dist;
        const double d = (p.pos - pos).norm();
        if (d < gate && d < best_dist) {
          best_dist = d;
          best = static_cast<int>(i);
        }
      }
    }
    if (best < 0) {
      Player fresh;
      fresh.track_id = next_track_id_++;
      players_.push_back(fresh);
      matched.push_back(false);
      best = static_cast<int>(players_.size()) - 1;
    }
    Player& p = players_[static_cast<std::size_t>(best)];
    matched[static_cast<std::size_t>(best)] = true;
    if (team != TeamRelation::Unknown) p.team = team;
    if (seen.unum > 0) p.unum = seen.unum;
    if (seen.goalie) p.goalie = true;
    if (seen.dist_chg && seen.dir_chg) {
      p.vel = seenToVelocity(self_.vel, head, seen.dist, seen.dir, *seen.dist_chg, *seen.dir_chg);
      p.vel_seen_cycle = now;
    } else if (now - p.last_seen_cycle > 2) {
      p.vel = Vec2::Zero();
    }
    if (seen.body_dir) {
      p.body = head + AngleDeg(*seen.body_dir);
      p.body_seen_cycle = now;
    }
    if (seen.head_dir) p.head = head + AngleDeg(*seen.head_dir);
    p.pos = pos;
    p.pos_error = 0.05 * seen.dist + self_.pos_error;
    p.last_seen_cycle = now;
    p.last_seen_step = step_;
    p.tackling = seen.tackling;
    p.kicked = seen.kicked;
    if (!objectsMove()) p.vel = Vec2::Zero();
  }

  // Entries that should have been seen but were not are stale; entries lost long ago are dropped.
  for (std::size_t i = 0; i < players_.size(); ++i) {
    Player& p = players_[i];
    if (matched[i]) continue;
    if (p.last_seen_cycle < now && shouldBeVisible(self_.pos, head, self_.view_width, p.pos, 40.0))
      p.last_seen_cycle = std::min(p.last_seen_cycle, now - static_cast<int>(kConfidenceHorizon) / 2);
  }
  std::erase_if(players_, [&](const Player& p) {
    return p.confidence(now) <= 0.0 && (p.unum == 0 || p.team == TeamRelation::Unknown);
  });
}

}  // namespace pg
