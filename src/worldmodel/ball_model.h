#pragma once
// Noise-free motion of a free ball (spec 4.2 with no acceleration): pos += vel, vel *= decay.
#include <cmath>

#include "common/geom/vector2.h"

namespace pg {

// Position after n steps: pos + vel * (1 - decay^n) / (1 - decay).
inline Vec2 ballPositionAfter(const Vec2& pos, const Vec2& vel, int n, double decay) {
  if (n <= 0) return pos;
  return pos + vel * ((1.0 - std::pow(decay, n)) / (1.0 - decay));
}
inline Vec2 ballVelocityAfter(const Vec2& vel, int n, double decay) {
  return n <= 0 ? vel : Vec2(vel * std::pow(decay, n));
}
// Distance a ball started at `speed` covers in n steps, and in the limit n -> infinity.
inline double ballTravelDistance(double speed, int n, double decay) {
  return speed * (1.0 - std::pow(decay, n)) / (1.0 - decay);
}
inline double ballFinalDistance(double speed, double decay) { return speed / (1.0 - decay); }
// First speed needed so that a ball covering `distance` still has `arrival_speed` when it gets there:
// the travelled distance equals (v0 - v_end) / (1 - decay) for any number of steps.
inline double ballFirstSpeedForArrival(double distance, double arrival_speed, double decay) {
  return arrival_speed + distance * (1.0 - decay);
}
// Steps until a ball started at `speed` has covered `distance`; -1 if it stops short.
inline int ballCyclesToTravel(double distance, double speed, double decay) {
  if (distance <= 0.0) return 0;
  const double rest = 1.0 - distance * (1.0 - decay) / speed;
  if (rest <= 0.0) return -1;
  return static_cast<int>(std::ceil(std::log(rest) / std::log(decay) - 1e-9));
}

}  // namespace pg
