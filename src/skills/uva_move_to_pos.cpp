#include "skills/uva_move_to_pos.h"

#include <algorithm>
#include <cmath>

#include "skills/skills.h"

namespace pg::skills {

double uvaPowerForDash(const Self& self, const ServerParam& sp, const Vec2& to_target, int cycles) {
  const double along = rotated(to_target, -self.body).x();
  const int n = std::max(cycles, 1);
  // UvA takes the server's player_decay and dash_power_rate here, not the player type's.
  const double decay = sp.player_decay;
  double speed = along * (1.0 - decay) / (1.0 - std::pow(decay, n));
  speed = std::min(speed, sp.player_speed_max);
  speed -= rotated(self.vel, -self.body).x();
  const double power = speed / (sp.dash_power_rate * std::max(self.effort, 1e-6));
  return std::clamp(power, std::max(sp.minpower, sp.min_dash_power), std::min(sp.maxpower, sp.max_dash_power));
}

Vec2 uvaDriftedPosition(const Self& self, int n) {
  Vec2 pos = self.pos, vel = self.vel;
  for (int i = 0; i < n; ++i) {
    pos += vel;
    vel *= self.type.player_decay;
  }
  return pos;
}

BodyCommand uvaMoveToPos(const Self& self, const ServerParam& sp, const Vec2& target, int cycles) {
  const double kick_dist = self.kickableArea(sp);
  const Vec2 pred = uvaDriftedPosition(self, std::min(cycles, 4));
  const Vec2 heading = polar(1.0, self.body);
  const Vec2 rel = target - pred;
  const double off_line = std::fabs(heading.x() * rel.y() - heading.y() * rel.x());
  const double angle = (directionOf(rel) - self.body).degrees();
  const double dist = (self.pos - target).norm();
  const double ratio = dist > 20.0 ? 3.0 : (dist > 10.0 ? 2.0 : 0.9);
  if (off_line > ratio * kick_dist || (rel.norm() > 2.5 && std::fabs(angle) > 90.0))
    return BodyCommand::turn(turnMomentFor(angle, self, sp));
  const double power = uvaPowerForDash(self, sp, target - self.pos, cycles);
  if (std::fabs(power) < 1e-9) return BodyCommand::none();
  return BodyCommand::dash(power, 0.0);
}

void uvaPredictStep(Self& state, const BodyCommand& command, const ServerParam& sp) {
  const PlayerType& type = state.type;
  if (command.kind == BodyCommand::Kind::Turn) {
    const double moment = std::clamp(command.power, sp.minmoment, sp.maxmoment);
    state.body += AngleDeg(moment / (1.0 + type.inertia_moment * state.vel.norm()));
  } else if (command.kind == BodyCommand::Kind::Dash) {
    // A negative power accelerates backwards along the body: the same vector with its sign.
    state.vel += polar(command.power * type.dash_power_rate * type.effort_max, state.body);
    if (const double speed = state.vel.norm(); speed > sp.player_speed_max) state.vel *= sp.player_speed_max / speed;
  }
  state.pos += state.vel;
  state.vel *= type.player_decay;
}

Self uvaForecastRun(const Self& self, const ServerParam& sp, const Vec2& target, int cycles) {
  Self state = self;
  for (int left = cycles; left > 0; --left) uvaPredictStep(state, uvaMoveToPos(state, sp, target, left), sp);
  return state;
}

}  // namespace pg::skills
