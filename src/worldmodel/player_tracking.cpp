// Players from a see: identify each sighting with a remembered player, then update it.
//
// Association, in order of reliability:
//  1. a sighting with team and number belongs to the track with that team and number;
//  2. the remaining sightings are paired with the remaining tracks greedily, closest pair first, among
//     compatible pairs (same team or a track of unknown team; a numbered sighting only takes over an
//     anonymous track) within the distance the player could have moved since its last sighting plus
//     the see's distance error. Sightings without a team name ((p) far away or (P) behind us) use a
//     tighter gate: they must not drag a numbered track onto another player standing next to us;
//  3. what is left starts a new track.
// Gates count sensor steps, not cycles, because players also move while the time stands still.
#include <algorithm>
#include <cmath>
#include <tuple>
#include <vector>

#include "worldmodel/localisation.h"
#include "worldmodel/world_model.h"

namespace pg {
namespace {

bool shouldBeSeen(const Vec2& self_pos, AngleDeg head, ViewWidth width, const Vec2& p, double max_dist) {
  const Vec2 d = p - self_pos;
  const double dist = d.norm();
  if (dist > max_dist) return false;
  if (dist < 2.5) return true;  // within visible_distance everything shows, at least anonymously
  return angleBetween(directionOf(d), head) < viewAngleDeg(width) * 0.5 - 5.0;
}

}  // namespace

void WorldModel::updatePlayersFromSee(const VisualObservation& see) {
  const AngleDeg head = self_.head();
  const int now = see.time;

  std::vector<Sighting>& sightings = sightings_;
  sightings.clear();
  for (const SeenPlayer& seen : see.players) {
    if (seen.dist < 0.0) continue;
    TeamRelation team = TeamRelation::Unknown;
    if (!seen.team.empty()) team = seen.team == team_name_ ? TeamRelation::Ours : TeamRelation::Theirs;
    if (team == TeamRelation::Ours && seen.unum == self_.unum) continue;
    sightings.push_back({&seen, team, self_.pos + polar(seen.dist, head + AngleDeg(seen.dir))});
  }
  std::vector<char>& taken = taken_;
  taken.assign(players_.size(), 0);

  // 1. exact identity
  for (Sighting& s : sightings) {
    if (s.seen->unum <= 0 || s.team == TeamRelation::Unknown) continue;
    for (std::size_t i = 0; i < players_.size(); ++i)
      if (!taken[i] && players_[i].team == s.team && players_[i].unum == s.seen->unum) {
        s.track = static_cast<int>(i);
        taken[i] = 1;
        break;
      }
  }
  // 2. nearest compatible pairs within the gates
  auto& pairs = pairs_;  // distance, sighting, track
  pairs.clear();
  for (std::size_t k = 0; k < sightings.size(); ++k) {
    const Sighting& s = sightings[k];
    if (s.track >= 0) continue;
    for (std::size_t i = 0; i < players_.size(); ++i) {
      const Player& p = players_[i];
      if (taken[i]) continue;
      if (s.team != TeamRelation::Unknown && p.team != TeamRelation::Unknown && p.team != s.team) continue;
      if (s.seen->unum > 0 && p.unum > 0) continue;  // a different known number
      const double since = static_cast<double>(std::max(step_ - p.last_seen_step, 1L));
      double gate = 1.0 + 1.1 * since + 0.1 * s.seen->dist;
      // Players may be placed anywhere by (move) before kick-off and after a goal.
      if (canMove()) gate = 1e9;
      if (s.team == TeamRelation::Unknown) gate = std::min(gate, 0.8 + 0.5 * since + 0.05 * s.seen->dist);
      const double d = (p.pos - s.pos).norm();
      if (d < gate) pairs.emplace_back(d, k, i);
    }
  }
  std::sort(pairs.begin(), pairs.end());
  for (const auto& [d, k, i] : pairs) {
    if (sightings[k].track >= 0 || taken[i]) continue;
    sightings[k].track = static_cast<int>(i);
    taken[i] = 1;
  }
  // 3. new tracks
  for (Sighting& s : sightings) {
    if (s.track >= 0) continue;
    Player fresh;
    fresh.track_id = next_track_id_++;
    players_.push_back(fresh);
    taken.push_back(1);
    s.track = static_cast<int>(players_.size()) - 1;
  }

  for (const Sighting& s : sightings) {
    const SeenPlayer& seen = *s.seen;
    Player& p = players_[static_cast<std::size_t>(s.track)];
    if (s.team != TeamRelation::Unknown) p.team = s.team;
    if (seen.unum > 0) p.unum = seen.unum;
    if (seen.goalie) p.goalie = true;
    if (seen.dist_chg && seen.dir_chg) {
      p.vel = seenToVelocity(self_.vel, head, seen.dist, seen.dir, *seen.dist_chg, *seen.dir_chg);
      p.vel_seen_cycle = now;
    } else if (step_ - p.last_seen_step > 2) {
      p.vel = Vec2::Zero();
    }
    if (seen.body_dir) {
      p.body = head + AngleDeg(*seen.body_dir);
      p.body_seen_cycle = now;
    }
    if (seen.head_dir) p.head = head + AngleDeg(*seen.head_dir);
    // Same blend as for the ball: the log-quantised distance is off by up to 5 %, and a track seen a
    // step or two ago predicts the position about as well at mid range.
    const double measure_sigma = 0.03 * seen.dist + 0.05;
    const bool recent = p.last_seen_step >= 0 && step_ - p.last_seen_step <= 2 && !canMove();
    if (recent && (s.pos - p.pos).norm() < 3.0 * std::hypot(p.pos_error, measure_sigma) + 0.3) {
      const double gain = p.pos_error * p.pos_error / (p.pos_error * p.pos_error + measure_sigma * measure_sigma);
      p.pos += gain * (s.pos - p.pos);
      p.pos_error = std::sqrt(1.0 - gain) * p.pos_error;
    } else {
      p.pos = s.pos;
      p.pos_error = measure_sigma + self_.pos_error;
    }
    p.last_seen_cycle = now;
    p.last_seen_step = step_;
    p.tackling = seen.tackling;
    p.kicked = seen.kicked;
    if (!objectsMove()) p.vel = Vec2::Zero();
  }

  // Tracks that should have been seen but were not; anonymous ones lost long ago are dropped.
  if (ghost_removal_ == GhostRemoval::Fade)
    fadeUnseenPlayers(now);
  else
    removeGhostOpponents(now);
  std::erase_if(players_, [&](const Player& p) {
    return p.confidence(now) <= 0.0 && (p.unum == 0 || p.team == TeamRelation::Unknown);
  });
}

void WorldModel::fadeUnseenPlayers(int now) {
  const AngleDeg head = self_.head();
  for (Player& p : players_) {
    if (p.last_seen_step == step_) continue;
    if (p.last_seen_cycle < now && shouldBeSeen(self_.pos, head, self_.view_width, p.pos, 40.0))
      p.last_seen_cycle = std::min(p.last_seen_cycle, now - static_cast<int>(kConfidenceHorizon) / 2);
  }
}

void WorldModel::removeGhostOpponents(int now) {
  const AngleDeg head = self_.head();
  const double half_view = viewAngleDeg(self_.view_width) * 0.5;
  const double inner = 0.65 * half_view;  // UvA shrinks the cone by 35 % against angle noise
  for (Player& p : players_) {
    if (p.last_seen_step == step_ || p.team != TeamRelation::Theirs || p.goalie) continue;
    if (p.confidence(now) <= 0.0) continue;
    const Vec2 rel = p.pos - self_.pos;
    const double off = (directionOf(rel) - head).degrees();
    if (std::abs(off) >= inner) continue;
    if (std::abs(off) + 20.0 > inner) {
      // Near the edge: it has probably just stepped out of view on that side.
      const Vec2 edge = self_.pos + polar(rel.norm(), head + AngleDeg(off > 0.0 ? half_view : -half_view));
      const double since = static_cast<double>(std::max(step_ - p.last_seen_step, 1L));
      if ((edge - p.pos).norm() < since * sp_.player_speed_max) p.pos = edge;
    } else {
      p.last_seen_cycle = now - static_cast<int>(kConfidenceHorizon);  // forgotten
    }
  }
}

}  // namespace pg
