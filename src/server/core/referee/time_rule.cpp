#include "server/core/referee/time_rule.h"

#include "server/core/mode_clock.h"
#include "server/core/referee/field_areas.h"
#include "server/core/simulation.h"

namespace pg::server {

void TimeRule::endGame(const char* message) {
  sim_.announce(message);
  sim_.changePlayMode(PlayMode::TimeOver);
}

void TimeRule::analyse() {
  const GameState& g = sim_.state().game;
  if (isClockStopped(g.play_mode)) return;
  const ServerParam& sp = sim_.serverParam();
  const int half = sp.halfTimeCycles();
  if (half <= 0) return;  // negative half_time: no time limit
  const int normal_time = half * sp.nr_normal_halfs;
  const int extra_half = sp.extraHalfTimeCycles();
  const int maximum_time = normal_time + extra_half * sp.nr_extra_halfs;
  const bool drawn = g.score[0] == g.score[1];

  if (g.time >= maximum_time) {
    if (sp.penalty_shoot_outs && drawn) return;  // the PenaltyRule takes over
    endGame("time_up");
    return;
  }
  if (g.time >= normal_time) {
    const int extra_count = (half_time_count_ + 1) - sp.nr_normal_halfs;
    if (!sim_.teamEnabled(Side::Left) || !sim_.teamEnabled(Side::Right)) {
      endGame("time_up_without_a_team");
    } else if (sp.golden_goal && !drawn) {
      endGame("time_up");
    } else if (g.time >= normal_time + extra_half * extra_count) {
      if (extra_count == 0 && !drawn) {
        endGame("time_up");
      } else {
        ++half_time_count_;
        sim_.announce("time_extended");
        sim_.callHalfTime(half_time_count_ % 2 == 0 ? Side::Left : Side::Right, half_time_count_);
        placePlayersInTheirField(sim_);
      }
    }
    return;
  }
  if (g.time >= half * (half_time_count_ + 1)) {
    ++half_time_count_;
    sim_.announce("half_time");
    sim_.callHalfTime(half_time_count_ % 2 == 0 ? Side::Left : Side::Right, half_time_count_);
    placePlayersInTheirField(sim_);
  }
}

}  // namespace pg::server
