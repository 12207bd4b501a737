#include "server/core/physics.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace pg::server {
namespace {

constexpr double kEps = 1e-10;

double slowness(const ServerParam& sp, const PlayerState& p) {
  if (p.pos.y() >= 0.0) return 1.0;
  return p.id.side == Side::Left ? sp.slowness_on_top_for_left_team : sp.slowness_on_top_for_right_team;
}

Vec2 legAcceleration(const PlayerState& p, const LegCommand& leg, double consumed, const PlayerType& type,
                     const ServerParam& sp) {
  const double power = clampDashPower(sp, leg.power < 0.0 ? -consumed : consumed * 2.0);
  double magnitude = std::fabs(p.effort * power * dashDirectionRate(sp, leg.dir) * type.dash_power_rate);
  magnitude /= slowness(sp, p);
  Vec2 accel = polar(magnitude, AngleDeg(p.body_committed + leg.dir));
  return power < 0.0 ? Vec2(-accel) : accel;
}

// Centres of the goal posts: (±(52.5 - r), ±(goal_width/2 + r)).
Vec2 nearestPost(const Vec2& pos, const ServerParam& sp) {
  const double x = ServerParam::kPitchLength * 0.5 - ServerParam::kGoalPostRadius;
  const double y = sp.goal_width * 0.5 + ServerParam::kGoalPostRadius;
  return {pos.x() > 0 ? x : -x, pos.y() > 0 ? y : -y};
}

// Mirrors `v` about the line through the origin perpendicular to `normal` (a bounce).
Vec2 reflect(const Vec2& v, const Vec2& normal) {
  const Vec2 n = normal.normalized();
  return v - 2.0 * v.dot(n) * n;
}

// First point where the segment a->b enters the circle, if it does.
bool segmentEntersCircle(const Vec2& a, const Vec2& b, const Vec2& c, double r, Vec2& hit) {
  const Vec2 d = b - a;
  const double len2 = d.squaredNorm();
  if (len2 < kEps * kEps) return false;
  const Vec2 f = a - c;
  const double bq = 2.0 * f.dot(d);
  const double cq = f.squaredNorm() - r * r;
  const double disc = bq * bq - 4.0 * len2 * cq;
  if (disc <= 0.0) return false;
  const double t = (-bq - std::sqrt(disc)) / (2.0 * len2);
  if (t < 0.0 || t > 1.0) return false;
  hit = a + t * d;
  return true;
}

}  // namespace

double clampDashPower(const ServerParam& sp, double power) {
  return std::clamp(power, sp.min_dash_power, sp.max_dash_power);
}

double clampDashDirection(const ServerParam& sp, double dir) {
  dir = std::clamp(dir, sp.min_dash_angle, sp.max_dash_angle);
  if (sp.dash_angle_step >= kEps) dir = sp.dash_angle_step * std::rint(dir / sp.dash_angle_step);
  return dir;
}

double dashDirectionRate(const ServerParam& sp, double dir_deg) {
  const double a = std::fabs(dir_deg);
  const double rate = a > 90.0 ? sp.back_dash_rate - (sp.back_dash_rate - sp.side_dash_rate) * (1.0 - (a - 90.0) / 90.0)
                               : sp.side_dash_rate + (1.0 - sp.side_dash_rate) * (1.0 - a / 90.0);
  return std::clamp(rate, 0.0, 1.0);
}

bool applyDashEffect(PlayerState& p, const PlayerType& type, const ServerParam& sp, const Noise& noise) {
  const LegCommand& left = p.slots.left;
  const LegCommand& right = p.slots.right;
  const bool left_dash = left.type == LegCommand::Type::Dash;
  const bool right_dash = right.type == LegCommand::Type::Dash;
  if (!left_dash && !right_dash) return false;
  // A leg without a dash command has power 0 and wants no stamina.
  const double lp = left_dash ? left.power : 0.0;
  const double rp = right_dash ? right.power : 0.0;
  double left_use = lp < 0.0 ? -lp : lp * 0.5;
  double right_use = rp < 0.0 ? -rp : rp * 0.5;
  double consumed = left_use + right_use;
  if (consumed < 1e-5) return true;  // counted, but no effect
  consumed = std::min(consumed, p.stamina + type.extra_stamina);
  // The real server computes the right share with the already-rescaled left share, so a capped
  // ordinary dash splits unevenly and turns the body (fixture experiment e). Kept on purpose.
  left_use = consumed * left_use / (left_use + right_use);
  right_use = consumed * right_use / (left_use + right_use);

  const LegCommand left_leg = left_dash ? left : LegCommand{LegCommand::Type::Dash, 0.0, 0.0};
  const LegCommand right_leg = right_dash ? right : LegCommand{LegCommand::Type::Dash, 0.0, 0.0};
  const Vec2 left_acc = legAcceleration(p, left_leg, left_use, type, sp);
  const Vec2 right_acc = legAcceleration(p, right_leg, right_use, type, sp);
  const Vec2 body_unit = unitVector(AngleDeg(p.body_committed));
  const Vec2 vel_l = p.vel + left_acc;
  const Vec2 vel_r = p.vel + right_acc;
  const Vec2 new_vel = (vel_l + vel_r) / 2.0;
  p.accel += new_vel - p.vel;
  if (left_dash) {
    const double omega = (vel_l.dot(body_unit) - vel_r.dot(body_unit)) / (type.player_size * 2.0);  // radians
    const double rand = sp.player_rand * (p.id.side == Side::Left ? sp.prand_factor_l : sp.prand_factor_r);
    p.body = normalizeDeg(p.body_committed + (1.0 + noise(-rand, rand)) * omega * kDegPerRad);
  }
  p.stamina = std::max(0.0, p.stamina - consumed);
  return true;
}

double turnedBody(double body_committed, double moment, double speed, const PlayerType& type, const ServerParam& sp,
                  const Noise& noise) {
  const double m = std::clamp(moment, sp.minmoment, sp.maxmoment);
  const double r = sp.player_rand;
  return normalizeDeg(body_committed + (1.0 + noise(-r, r)) * m / (1.0 + type.inertia_moment * speed));
}

KickResult kickAcceleration(const PlayerState& p, const BallState& ball, double power, double dir,
                            const PlayerType& type, const ServerParam& sp) {
  power = std::clamp(power, sp.minpower, sp.maxpower);
  dir = std::clamp(dir, sp.minmoment, sp.maxmoment);
  const Vec2 rel = ball.pos - p.pos;
  const double dir_diff = std::fabs((directionOf(rel) - AngleDeg(p.body_committed)).radians());
  const double dist_ball = rel.norm() - type.player_size - sp.ball_size;
  const double eff_power = power * type.kick_power_rate *
                           (1.0 - 0.25 * dir_diff / std::numbers::pi - 0.25 * dist_ball / type.kickable_margin);
  KickResult result;
  result.accel = polar(eff_power, AngleDeg(dir + p.body_committed));
  const double pos_rate = 0.5 + 0.25 * (dir_diff / std::numbers::pi + dist_ball / type.kickable_margin);
  const double speed_rate = 0.5 + 0.5 * (ball.vel.norm() / (sp.ball_speed_max * sp.ball_decay));
  result.max_noise = type.kick_rand * (power / sp.maxpower) * (pos_rate + speed_rate);
  return result;
}

bool moveBody(MovingBody b, const ServerParam& sp, const Noise& noise) {
  if (b.accel.x() != 0.0 || b.accel.y() != 0.0) {
    const double a = b.accel.norm();
    if (a > b.max_accel) b.accel *= b.max_accel / a;
    b.vel += b.accel;
    const double s = b.vel.norm();
    if (s > b.max_speed) b.vel *= b.max_speed / s;
  }
  b.vel += polar(noise(0.0, b.rand * b.vel.norm()), AngleDeg::fromRadians(noise(-std::numbers::pi, std::numbers::pi)));

  bool post_hit = false;
  const double radius = ServerParam::kGoalPostRadius + b.size;
  // Already overlapping a post: pushed out and bounced.
  Vec2 post = nearestPost(b.pos, sp);
  if ((b.pos - post).norm() < radius) {
    Vec2 diff = b.pos - post;
    if (diff.norm() < kEps) diff = Vec2(radius, 0.0);
    b.pos = post + diff.normalized() * radius * (1.0 + 1e-9);
    if (b.vel.norm() > 0.0) b.vel = reflect(b.vel, post - b.pos);
    post_hit = true;
  }
  // Path through a post: stop at the contact point and reflect the rest of the movement.
  Vec2 target = b.pos + b.vel;
  for (int bounce = 0; bounce < 4; ++bounce) {
    Vec2 hit;
    const std::array<Vec2, 2> candidates = {nearestPost(b.pos, sp), nearestPost(target, sp)};
    bool found = false;
    for (const Vec2& c : candidates) {
      if (!segmentEntersCircle(b.pos, target, c, radius, hit)) continue;
      const Vec2 normal = c - hit;
      const Vec2 rest = reflect(target - hit, normal);
      b.pos = hit - normal.normalized() * kEps;
      target = b.pos + rest;
      b.vel = rest.norm() > 0 ? Vec2(rest.normalized() * b.vel.norm()) : Vec2(reflect(b.vel, normal));
      post_hit = found = true;
      break;
    }
    if (!found) break;
  }
  b.pos = target;
  b.vel *= b.decay;
  b.accel.setZero();
  return post_hit;
}

void updateStamina(PlayerState& p, const PlayerType& type, const ServerParam& sp) {
  if (p.stamina <= sp.recover_dec_thr * sp.stamina_max) {
    if (p.recovery > sp.recover_min) p.recovery -= sp.recover_dec;
    p.recovery = std::max(p.recovery, sp.recover_min);
  }
  if (p.stamina <= sp.effort_dec_thr * sp.stamina_max) {
    if (p.effort > type.effort_min) p.effort -= sp.effort_dec;
    p.effort = std::max(p.effort, type.effort_min);
  }
  if (p.stamina >= sp.effort_inc_thr * sp.stamina_max && p.effort < type.effort_max)
    p.effort = std::min(p.effort + sp.effort_inc, type.effort_max);
  double inc = std::min(p.recovery * type.stamina_inc_max, sp.stamina_max - p.stamina);
  if (sp.stamina_capacity >= 0.0) inc = std::min(inc, p.capacity);
  p.stamina = std::min(p.stamina + inc, sp.stamina_max);
  if (sp.stamina_capacity >= 0.0) p.capacity = std::max(0.0, p.capacity - inc);
}

}  // namespace pg::server
