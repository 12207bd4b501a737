#include "server/core/player_types.h"

#include <random>
#include <utility>

namespace pg::server {
namespace {

constexpr int kMaxTrials = 1000;
constexpr double kEps = 1e-10;

// One uniform delta per trade-off. The real server keeps the draw even when the range is empty
// (min == max returns min without touching the engine), which keeps the stream aligned.
double delta(std::mt19937& engine, double lo, double hi) {
  if (lo == hi) return lo;
  if (lo > hi) std::swap(lo, hi);
  std::uniform_real_distribution<double> dist(lo, hi);
  return dist(engine);
}

// Draws one candidate; false when a trade-off produced an invalid value (the trial is retried).
bool drawCandidate(std::mt19937& e, const ServerParam& sp, const PlayerParam& pp, PlayerType& t) {
  double d = delta(e, pp.player_speed_max_delta_min, pp.player_speed_max_delta_max);
  t.player_speed_max = sp.player_speed_max + d;
  if (t.player_speed_max <= 0.0) return false;
  t.stamina_inc_max = sp.stamina_inc_max + d * pp.stamina_inc_max_delta_factor;
  if (t.stamina_inc_max <= 0.0) return false;

  d = delta(e, pp.player_decay_delta_min, pp.player_decay_delta_max);
  t.player_decay = sp.player_decay + d;
  if (t.player_decay <= 0.0) return false;
  t.inertia_moment = sp.inertia_moment + d * pp.inertia_moment_delta_factor;
  if (t.inertia_moment < 0.0) return false;

  d = delta(e, pp.dash_power_rate_delta_min, pp.dash_power_rate_delta_max);
  t.dash_power_rate = sp.dash_power_rate + d;
  if (t.dash_power_rate <= 0.0) return false;
  t.player_size = sp.player_size + d * pp.player_size_delta_factor;
  if (t.player_size <= 0.0) return false;

  d = delta(e, pp.new_dash_power_rate_delta_min, pp.new_dash_power_rate_delta_max);
  t.dash_power_rate = sp.dash_power_rate + d;
  if (t.dash_power_rate <= 0.0) return false;
  t.stamina_inc_max = sp.stamina_inc_max + d * pp.new_stamina_inc_max_delta_factor;
  if (t.stamina_inc_max <= 0.0) return false;

  d = delta(e, pp.kickable_margin_delta_min, pp.kickable_margin_delta_max);
  t.kickable_margin = sp.kickable_margin + d;
  if (t.kickable_margin <= 0.0) return false;
  t.kick_rand = sp.kick_rand + d * pp.kick_rand_delta_factor;
  if (t.kick_rand < 0.0) return false;

  d = delta(e, pp.extra_stamina_delta_min, pp.extra_stamina_delta_max);
  t.extra_stamina = sp.extra_stamina + d;
  if (t.extra_stamina < 0.0) return false;
  t.effort_max = sp.effort_init + d * pp.effort_max_delta_factor;
  t.effort_min = sp.effort_min + d * pp.effort_min_delta_factor;
  if (t.effort_max <= 0.0 || t.effort_min <= 0.0) return false;

  d = delta(e, pp.kick_power_rate_delta_min, pp.kick_power_rate_delta_max);
  t.kick_power_rate = sp.kick_power_rate + d;
  t.foul_detect_probability = sp.foul_detect_probability + d * pp.foul_detect_probability_delta_factor;

  t.catchable_area_l_stretch = delta(e, pp.catchable_area_l_stretch_min, pp.catchable_area_l_stretch_max);

  // Accept only types whose full-effort terminal speed lies in [speed_max_min, speed_max].
  const double real_speed_max = sp.maxpower * t.dash_power_rate * t.effort_max / (1.0 - t.player_decay);
  return sp.player_speed_max_min - kEps < real_speed_max && real_speed_max < t.player_speed_max + kEps;
}

}  // namespace

std::vector<PlayerType> generatePlayerTypes(const ServerParam& sp, const PlayerParam& pp, std::uint32_t seed) {
  std::mt19937 engine(seed);
  const PlayerType defaults = PlayerType::fromServerParam(sp);
  const int count = pp.player_types > 0 ? pp.player_types : 1;
  std::vector<PlayerType> types;
  types.reserve(count);
  types.push_back(defaults);
  for (int id = 1; id < count; ++id) {
    PlayerType candidate = defaults;
    bool accepted = false;
    for (int trial = 0; trial < kMaxTrials && !accepted; ++trial) {
      candidate = defaults;
      accepted = drawCandidate(engine, sp, pp, candidate);
    }
    PlayerType t = accepted ? candidate : defaults;
    t.id = id;
    types.push_back(t);
  }
  return types;
}

}  // namespace pg::server
