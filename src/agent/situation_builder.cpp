#include "agent/situation_builder.h"

#include <algorithm>

namespace pg {
namespace {

KnownPlayer known(const Player& p) {
  KnownPlayer k;
  k.unum = p.unum;
  k.pos = p.pos;
  k.last_seen_cycle = p.last_seen_cycle;
  k.goalie = p.goalie;
  return k;
}

learning::SeenPlayer seen(const KnownPlayer& k) {
  learning::SeenPlayer p;
  if (k.unum > 0) p.unum = k.unum;
  p.position = k.pos;
  p.last_seen_cycle = k.last_seen_cycle;
  return p;
}

}  // namespace

Situation situationFrom(const WorldModel& wm, int cycles_in_mode, double known_player_confidence, bool uva_races,
                        double ball_known_confidence) {
  Situation s;
  s.cycle = wm.cycle();
  s.mode = wm.playMode();
  s.our_side = wm.side();
  s.cycles_in_mode = cycles_in_mode;
  const Self& self = wm.self();
  s.self_unum = self.unum;
  s.self_goalie = self.goalie;
  s.self_pos = self.pos;
  s.stamina = self.stamina;
  s.recovery = self.recovery;
  s.ball_known = wm.ballConfidence() >= ball_known_confidence;
  s.ball_pos = wm.ball().pos;
  s.ball_vel = wm.ball().vel;
  if (s.mode == PlayMode::KickOffLeft || s.mode == PlayMode::KickOffRight) {
    // The referee has put the ball on the centre spot, whether we have seen it there yet or not.
    s.ball_pos = Vec2::Zero();
    s.ball_vel = Vec2::Zero();
    s.ball_known = true;
  }
  s.ball_kickable = wm.ballKickable();
  s.ball_catchable = wm.ballCatchable();
  s.ball_last_touched_by_us = wm.ballLastTouchedByUs();
  const InterceptResult own_intercept = wm.selfIntercept();
  s.self_intercept_cycles = own_intercept.cycles;
  s.self_intercept_pos = own_intercept.ball_pos;
  const int now = wm.cycle();
  // A teammate's intercept estimate is the dearest part of a cycle's thinking, and only the play-on
  // choice of who goes for the ball (selfInterceptsBall) reads it.
  const bool in_play = s.mode == PlayMode::PlayOn || s.mode == PlayMode::DropBall;
  const bool intercepts_read = (in_play || (uva_races && !s.moveAllowed())) && s.ball_known && !s.ball_kickable;
  // That choice only asks whether a teammate is faster than we are (ties go to us), so once we have
  // an estimate a teammate's looks no further than one cycle short of it: a teammate who needs longer
  // gets -1, which that choice treats the same as any estimate no shorter than ours.
  const int teammate_horizon =
      s.self_intercept_cycles >= 0 ? std::max(s.self_intercept_cycles - 1, 0) : kInterceptHorizon;
  const auto known_enough = [&](const Player* p) {
    if (p == nullptr) return false;
    const double confidence = p->confidence(now);
    return confidence > 0.0 && confidence >= known_player_confidence;
  };
  const auto teammates = wm.teammates();
  const auto opponents = wm.opponents();
  s.teammates.reserve(teammates.size());
  s.opponents.reserve(opponents.size());
  for (const Player* p : teammates) {
    if (!known_enough(p)) continue;
    KnownPlayer k = known(*p);
    if (intercepts_read) k.intercept_cycles = wm.playerIntercept(*p, teammate_horizon).cycles;
    s.teammates.push_back(k);
  }
  // Our team's best, for the opponents' horizon: an opponent slower than that changes no race.
  int ours = s.self_intercept_cycles;
  for (const KnownPlayer& k : s.teammates)
    if (k.intercept_cycles >= 0 && (ours < 0 || k.intercept_cycles < ours)) ours = k.intercept_cycles;
  const bool opponents_read = uva_races && !s.moveAllowed() && s.ball_known;
  for (const Player* p : opponents) {
    if (!known_enough(p)) continue;
    KnownPlayer k = known(*p);
    if (opponents_read) {
      k.intercept_cycles = wm.playerIntercept(*p, ours >= 0 ? std::max(ours - 1, 0) : kInterceptHorizon).cycles;
      if (k.intercept_cycles >= 0 && (s.fastest_opponent_cycles < 0 || k.intercept_cycles < s.fastest_opponent_cycles))
        s.fastest_opponent_cycles = k.intercept_cycles;
    }
    s.opponents.push_back(k);
  }
  return s;
}

learning::WorldView worldViewFrom(const Situation& s) {
  learning::WorldView v;
  v.current_cycle = s.cycle;
  v.self_unum = s.self_unum;
  v.self_position = s.self_pos;
  v.teammates.reserve(s.teammates.size());  // one allocation each, not one per doubling
  v.opponents.reserve(s.opponents.size());
  for (const KnownPlayer& k : s.teammates) v.teammates.push_back(seen(k));
  for (const KnownPlayer& k : s.opponents) v.opponents.push_back(seen(k));
  return v;
}

}  // namespace pg
