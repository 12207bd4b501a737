#include "server/sensors/visual_sensor.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "common/field/landmarks.h"
#include "server/sensors/player_serializer.h"

namespace pg::server {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kEps = 1.0e-10;
constexpr double kHalfLength = 52.5;
constexpr double kHalfWidth = 34.0;

double quantize(double v, double q) { return std::rint(v / q) * q; }

double normalizeRad(double a) {
  if (a < -kPi || a > kPi) {
    a = std::fmod(a + kPi, 2.0 * kPi);
    if (a < 0.0) a += 2.0 * kPi;
    a -= kPi;
  }
  return a;
}

int roundedDeg(double rad) { return static_cast<int>(std::rint(rad * 180.0 / kPi)); }

// Bernoulli draw that never consumes randomness for certain outcomes (p clamped to [0, 1]).
bool decide(double p, std::mt19937_64& rng) {
  if (p >= 1.0) return true;
  if (!(p > 0.0)) return false;
  return std::uniform_real_distribution<double>(0.0, 1.0)(rng) < p;
}

double fadeProbability(double dist, double far, double too_far) {
  if (too_far <= far) return dist > far ? 1.0 : 0.0;
  return (dist - far) / (too_far - far);
}

// Landmark names in wire form, "(f c)", "(g r)", built once.
const std::vector<std::string>& landmarkWireNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> v;
    for (const Landmark& l : landmarks()) v.push_back("(" + std::string(l.name) + ")");
    return v;
  }();
  return names;
}

}  // namespace

double viewAngleDeg(const PlayerState& player, const ServerParam& sp) {
  if (player.synch_see) {
    switch (player.view_width) {
      case ViewWidth::Narrow: return 60.0;
      case ViewWidth::Normal: return 120.0;
      case ViewWidth::Wide: return 180.0;
    }
  }
  switch (player.view_width) {
    case ViewWidth::Narrow: return sp.visible_angle * 0.5;
    case ViewWidth::Normal: return sp.visible_angle;
    case ViewWidth::Wide: return sp.visible_angle * 2.0;
  }
  return sp.visible_angle;
}

int synchSeeInterval(ViewWidth width) {
  switch (width) {
    case ViewWidth::Narrow: return 1;
    case ViewWidth::Normal: return 2;
    case ViewWidth::Wide: return 3;
  }
  return 2;
}

// Everything about the observer that every object's entry needs, computed once per message.
struct VisualSensor::Observer {
  const PlayerState* state;
  const PlayerType* type;
  const PlayerSerializer* dialect;  // the observer's protocol family
  VisualFade fade;
  Vec2 pos;
  Vec2 vel;
  double body_rad;
  double neck_rad;
  double head_rad;
  double half_view_rad;
  Vec2 head_unit;          // the head's direction
  double cos_view_margin;  // cos of the half view angle plus a margin (see surelyOutOfView)
  Vec2 focus_point;
  bool gaussian;
  double dist_qstep;
  double land_qstep;
  double dir_qstep = 0.1;

  double observed(double actual, double focus, double qstep, double rate, double focus_rate,
                  std::mt19937_64& rng) const {
    if (gaussian) {
      const double sigma = actual * rate + focus * focus_rate;
      if (!(sigma > 0.0)) return std::max(0.0, actual);
      return std::max(0.0, std::normal_distribution<double>(actual, sigma)(rng));
    }
    const double q_actual = std::exp(quantize(std::log(actual + kEps), qstep));
    // With the default focus (the observer itself) both terms are the same number, and
    // (x + x) / 2 == x exactly, so the second log/exp can be skipped without changing a bit.
    const double q_focus = focus == actual ? q_actual : std::exp(quantize(std::log(focus + kEps), qstep));
    const double obs = std::max(0.0, actual - ((focus - q_focus) + (actual - q_actual)) / 2.0);
    return quantize(obs, 0.1);
  }
  double movingDist(double actual, const Vec2& obj, std::mt19937_64& rng) const {
    return observed(actual, (obj - focus_point).norm(), dist_qstep, type->dist_noise_rate,
                    type->focus_dist_noise_rate, rng);
  }
  double landmarkDist(double actual, const Vec2& obj, std::mt19937_64& rng) const {
    return observed(actual, (obj - focus_point).norm(), land_qstep, type->land_dist_noise_rate,
                    type->land_focus_dist_noise_rate, rng);
  }
  // True only when `rel` (at distance `actual`) is outside the view cone by more than 1e-6 rad: a dot
  // product instead of atan2 for the many objects behind the observer. The margin is far above the
  // rounding of either computation, so this never disagrees with the exact test on relativeDir.
  bool surelyOutOfView(const Vec2& rel, double actual) const {
    return rel.x() * head_unit.x() + rel.y() * head_unit.y() < actual * cos_view_margin;
  }
  // Direction of a point relative to the head, radians in [-pi, pi].
  double relativeDir(const Vec2& rel) const {
    return normalizeRad(normalizeRad(std::atan2(rel.y(), rel.x()) - body_rad) - neck_rad);
  }
  // DISTCHG and DIRCHG of an object moving with obj_vel.
  void motion(const Vec2& obj_vel, const Vec2& rel, double actual, double noisy, double& dist_chg,
              double& dir_chg) const {
    if (actual == 0.0) {
      dist_chg = dir_chg = 0.0;
      return;
    }
    const Vec2 v = obj_vel - vel;
    const Vec2 e = rel / actual;
    const double radial = v.x() * e.x() + v.y() * e.y();
    double angular = (v.y() * e.x() - v.x() * e.y()) / actual * (180.0 / kPi);
    dir_chg = angular == 0.0 ? 0.0 : quantize(angular, dir_qstep);
    dist_chg = gaussian ? quantize(radial * (noisy / actual), 0.01) : noisy * quantize(radial / actual, 0.02);
  }
};

VisualSensor::VisualSensor(const ServerParam& sp, const std::vector<PlayerType>& types) : sp_(sp), types_(types) {}

void VisualSensor::build(const WorldState& world, PlayerId observer, std::mt19937_64& rng, MessageBuffer& out) const {
  const PlayerState& me = world.player(observer);
  Observer self;
  self.state = &me;
  self.type = &types_.at(static_cast<std::size_t>(me.type));
  self.pos = me.pos;
  self.vel = me.vel;
  self.body_rad = me.body_committed * kPi / 180.0;
  self.neck_rad = me.neck_committed * kPi / 180.0;
  self.head_rad = self.body_rad + self.neck_rad;
  self.half_view_rad = viewAngleDeg(me, sp_) * 0.5 * kPi / 180.0;
  self.head_unit = Vec2(std::cos(self.head_rad), std::sin(self.head_rad));
  self.cos_view_margin = std::cos(std::min(self.half_view_rad + 1.0e-6, kPi));
  self.dialect = &PlayerSerializer::forVersion(me.version);
  self.fade = self.dialect->fade(*self.type);
  if (self.dialect->focusPointNoise()) {
    const double focus_dir = self.head_rad + me.focus_dir * kPi / 180.0;
    self.focus_point = me.pos + Vec2(me.focus_dist * std::cos(focus_dir), me.focus_dist * std::sin(focus_dir));
  } else {
    self.focus_point = me.pos;
  }
  self.gaussian = me.gaussian_see;
  self.dist_qstep = sp_.quantize_step;
  self.land_qstep = sp_.quantize_step_l;

  out.put("(see ").putInt(world.game.time);
  addLandmarks(self, rng, out);
  addBall(self, world.ball, rng, out);
  for (const PlayerState& other : world.players) {
    if (!other.enabled || other.id == observer) continue;
    addPlayer(self, world, other, rng, out);
  }
  addLines(self, out);
  out.put(')');
}

void VisualSensor::addLandmarks(const Observer& self, std::mt19937_64& rng, MessageBuffer& out) const {
  const auto& marks = landmarks();
  const auto& names = landmarkWireNames();
  const double max_dist = self.type->flag_max_observation_length;
  for (std::size_t i = 0; i < marks.size(); ++i) {
    const Vec2 rel = marks[i].position - self.pos;
    const double actual = rel.norm();
    if (actual > sp_.visible_distance && self.surelyOutOfView(rel, actual)) continue;  // not seen, not felt
    const double ang = self.relativeDir(rel);
    const bool in_view = std::fabs(ang) < self.half_view_rad && actual < max_dist;
    if (!in_view && actual > sp_.visible_distance) continue;
    const double noisy = self.landmarkDist(actual, marks[i].position, rng);
    if (!in_view) {
      out.put(" (").put(marks[i].name[0] == 'g' ? "(G)" : "(F)").spaceNumber(noisy).spaceInt(roundedDeg(ang)).put(')');
      continue;
    }
    out.put(" (").put(names[i]).spaceNumber(noisy).spaceInt(roundedDeg(ang));
    const double p_no_vel =
        fadeProbability(noisy, self.fade.flag_far, self.fade.flag_too_far);
    if (!decide(p_no_vel, rng)) {
      double dist_chg = 0.0, dir_chg = 0.0;
      self.motion(Vec2(0.0, 0.0), rel, actual, noisy, dist_chg, dir_chg);
      out.spaceNumber(dist_chg).spaceNumber(dir_chg);
    }
    out.put(')');
  }
}

void VisualSensor::addBall(const Observer& self, const BallState& ball, std::mt19937_64& rng,
                           MessageBuffer& out) const {
  const Vec2 rel = ball.pos - self.pos;
  const double actual = rel.norm();
  const double ang = self.relativeDir(rel);
  const bool in_view = std::fabs(ang) < self.half_view_rad && actual < self.type->ball_max_observation_length;
  if (!in_view && actual > sp_.visible_distance) return;
  const double noisy = self.movingDist(actual, ball.pos, rng);
  if (!in_view) {
    out.put(" ((B)").spaceNumber(noisy).spaceInt(roundedDeg(ang)).put(')');
    return;
  }
  out.put(" ((b)").spaceNumber(noisy).spaceInt(roundedDeg(ang));
  const double p_no_vel = fadeProbability(noisy, self.fade.ball_far, self.fade.ball_too_far);
  if (!decide(p_no_vel, rng)) {
    double dist_chg = 0.0, dir_chg = 0.0;
    self.motion(ball.vel, rel, actual, noisy, dist_chg, dir_chg);
    out.spaceNumber(dist_chg).spaceNumber(dir_chg);
  }
  out.put(')');
}

void VisualSensor::addPlayer(const Observer& self, const WorldState& world, const PlayerState& other,
                             std::mt19937_64& rng, MessageBuffer& out) const {
  const Vec2 rel = other.pos - self.pos;
  const double actual = rel.norm();
  // Neither seen nor felt; only the Gaussian model draws a number (kept for the draw order).
  if (!self.gaussian && actual > sp_.visible_distance && self.surelyOutOfView(rel, actual)) return;
  const double ang = self.relativeDir(rel);
  const double noisy = self.movingDist(actual, other.pos, rng);
  const bool in_view = std::fabs(ang) < self.half_view_rad && actual < self.type->player_max_observation_length;
  if (!in_view) {
    if (actual <= sp_.visible_distance) out.put(" ((P)").spaceNumber(noisy).spaceInt(roundedDeg(ang)).put(')');
    return;
  }
  const int dir = roundedDeg(ang);
  if (decide(fadeProbability(noisy, self.fade.team_far, self.fade.team_too_far), rng)) {
    out.put(" ((p)").spaceNumber(noisy).spaceInt(dir).put(')');
    return;
  }
  // The name: an opponent's team may be shown under a fixed name.
  const bool teammate = other.id.side == self.state->id.side;
  const std::string& fixed = other.id.side == Side::Left ? sp_.fixed_teamname_l : sp_.fixed_teamname_r;
  const std::string& team = (!teammate && !fixed.empty()) ? fixed : world.game.team_names[sideIndex(other.id.side)];
  const bool with_unum =
      !decide(fadeProbability(noisy, self.fade.unum_far, self.fade.unum_too_far), rng);
  out.put(" ((p \"").put(team).put('"');
  if (with_unum) {
    out.spaceInt(other.id.unum);
    if (other.goalie) out.put(" goalie");
  }
  out.put(')').spaceNumber(noisy).spaceInt(dir);
  if (with_unum) {
    double dist_chg = 0.0, dir_chg = 0.0;
    self.motion(other.vel, rel, actual, noisy, dist_chg, dir_chg);
    const double other_body = other.body_committed * kPi / 180.0;
    const double other_neck = other.neck_committed * kPi / 180.0;
    out.spaceNumber(dist_chg).spaceNumber(dir_chg);
    out.spaceInt(roundedDeg(normalizeRad(other_body - self.body_rad - self.neck_rad)));
    out.spaceInt(roundedDeg(normalizeRad(other_body + other_neck - self.body_rad - self.neck_rad)));
  }
  if (self.dialect->seesPointing() && other.arm.pointing(sp_.point_to_duration)) {
    // Arm direction relative to our head, blurred more the farther the pointer is.
    const Vec2 to_target = other.arm.target - other.pos;
    const double dir_rad = normalizeRad(std::atan2(to_target.y(), to_target.x()) - self.head_rad);
    const double min_sigma = 1.25 * kPi / 180.0;
    const double sigma = std::pow(actual / self.type->team_too_far_length, 4) * (kPi - min_sigma) + min_sigma;
    const double noisy_dir = std::normal_distribution<double>(dir_rad, sigma)(rng);
    out.spaceInt(static_cast<int>(normalizeRad(noisy_dir) * 180.0 / kPi));
  }
  self.dialect->seenPlayerState(other, out);
  out.put(')');
}

void VisualSensor::addLines(const Observer& self, MessageBuffer& out) const {
  const bool inside = std::fabs(self.pos.x()) < kHalfLength && std::fabs(self.pos.y()) < kHalfWidth;
  const int max_lines = inside ? 1 : 2;
  int shown = 0;
  const auto& lines = fieldLines();
  for (int i = 0; i < 4 && shown < max_lines; ++i) {
    // Outward normal of the line as seen from the observer's side, the signed distance to it and
    // the extent of the line along its own axis.
    const bool vertical = i < 2;
    const double at = vertical ? (i == 0 ? -kHalfLength : kHalfLength) : (i == 2 ? -kHalfWidth : kHalfWidth);
    const double own = vertical ? self.pos.x() : self.pos.y();
    // Facing the line from the pitch side looks outwards; from beyond it, inwards. Standing exactly
    // on a line counts as the pitch side.
    const bool low_end = (i == 0 || i == 2);
    const bool beyond = low_end ? own < at : own > at;
    const double outward = vertical ? (low_end ? kPi : 0.0) : (low_end ? -kPi * 0.5 : kPi * 0.5);
    const double normal = beyond ? normalizeRad(outward + kPi) : outward;
    const double to_line = at - own;
    const double sight = normalizeRad(normal - self.body_rad - self.neck_rad);
    if (std::fabs(sight) >= kPi * 0.5) continue;
    const double offset = to_line * std::tan(sight);
    const double hit = vertical ? self.pos.y() - offset : self.pos.x() + offset;
    const double extent = vertical ? kHalfWidth : kHalfLength;
    if (hit < -extent || hit > extent) continue;
    const double dist = quantize(std::exp(quantize(std::log(std::fabs(to_line / std::cos(sight)) + kEps),
                                                   sp_.quantize_step_l)),
                                 0.1);
    const int dir = sight > 0.0 ? roundedDeg(sight - kPi * 0.5) : roundedDeg(sight + kPi * 0.5);
    out.put(" ((").put(lines[static_cast<std::size_t>(i)].name).put(')').spaceNumber(dist).spaceInt(dir).put(')');
    ++shown;
  }
}

}  // namespace pg::server
