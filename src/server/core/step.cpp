// One simulator cycle (spec 4.1) and the collision model (4.3).
#include <algorithm>
#include <cmath>

#include "server/core/mode_clock.h"
#include "server/core/physics.h"
#include "server/core/referee/referees.h"
#include "server/core/simulation.h"

namespace pg::server {
namespace {

constexpr double kEps = 1e-10;

// Accumulated separation targets of one object within one collision pass.
struct CollisionTarget {
  Vec2 sum{0.0, 0.0};
  int count = 0;
  void add(const Vec2& p) {
    sum += p;
    ++count;
  }
};

}  // namespace

void Simulation::stepPlayers() {
  const Noise noise = [this](double lo, double hi) { return uniform(lo, hi); };
  for (PlayerState& p : state_.players) {
    if (applyDashEffect(p, types_[p.type], sp_, noise)) ++p.counters.dash;
    CommandSlots& s = p.slots;
    if (s.kick_cycles >= 0) --s.kick_cycles;
    if (s.dash_cycles >= 0) --s.dash_cycles;
    if (p.tackle_cycles > 0) --p.tackle_cycles;
    if (p.foul_charged_cycles > 0) --p.foul_charged_cycles;
    // The body slot stays taken while a tackle or foul freeze runs.
    if (s.kick_cycles <= 0 && p.tackle_cycles == 0 && p.foul_charged_cycles == 0) s.body_done = false;
    s.turn_neck_done = false;
    s.left = LegCommand{};
    s.right = LegCommand{};
    if (p.arm.timer < (1 << 20)) ++p.arm.timer;
  }
}

void Simulation::moveObjects() {
  const Noise noise = [this](double lo, double hi) { return uniform(lo, hi); };
  BallState& b = state_.ball;
  moveBody({b.pos, b.vel, b.accel, sp_.ball_size, sp_.ball_decay, sp_.ball_rand, sp_.ball_accel_max, sp_.ball_speed_max},
           sp_, noise);
  for (PlayerState& p : state_.players) {
    if (!p.enabled) continue;
    const PlayerType& t = types_[p.type];
    const double slow = p.pos.y() < 0.0 ? (p.id.side == Side::Left ? sp_.slowness_on_top_for_left_team
                                                                     : sp_.slowness_on_top_for_right_team)
                                        : 1.0;
    const double factor = sp_.team_actuator_noise ? (p.id.side == Side::Left ? sp_.prand_factor_l : sp_.prand_factor_r) : 1.0;
    p.body_committed = p.body;  // angles commit during the movement
    p.neck_committed = p.neck;
    if (moveBody({p.pos, p.vel, p.accel, t.player_size, t.player_decay, sp_.player_rand * factor,
                  sp_.player_accel_max * slow, t.player_speed_max * slow},
                 sp_, noise))
      p.flags.post_collision = true;
  }
  collisions();
  if (state_.ball_holder) {
    const PlayerState& g = state_.player(*state_.ball_holder);
    b.pos = g.pos + polar(types_[g.type].player_size + sp_.ball_size, AngleDeg(g.body_committed));
  }
}

void Simulation::collisions() {
  std::array<bool, kMaxPlayers + 1> collided{};  // index kMaxPlayers = the ball
  const double ball_size = sp_.ball_size;
  for (int loop = 0; loop < 10; ++loop) {
    std::array<CollisionTarget, kMaxPlayers + 1> targets{};
    bool any = false;
    BallState& ball = state_.ball;
    for (PlayerState& p : state_.players) {
      if (!p.enabled || (state_.ball_holder && *state_.ball_holder == p.id)) continue;
      const double size = types_[p.type].player_size;
      if ((ball.pos - p.pos).squaredNorm() >= std::pow(ball_size + size, 2)) continue;
      any = true;
      p.flags.ball_collision = true;
      collided[p.id.index()] = true;
      referees_->ballTouched(p.id);
      if (state_.game.play_mode == PlayMode::PlayOn) {
        const Vec2 mid = (ball.pos + p.pos) / 2.0;
        const double half = (ball_size + size) / 2.0 + kEps;
        Vec2 to_ball = ball.pos - mid, to_player = p.pos - mid;
        if (to_ball.norm() < kEps && to_player.norm() < kEps) {
          const double a = uniform(-std::numbers::pi, std::numbers::pi);
          to_ball = Vec2(std::cos(a), std::sin(a));
          to_player = -to_ball;
        }
        targets[kMaxPlayers].add(mid + to_ball.normalized() * half);
        targets[p.id.index()].add(mid + to_player.normalized() * half);
        collided[kMaxPlayers] = true;
      } else {
        // Outside play_on the ball stays where the referee put it; only the player moves.
        Vec2 away = p.pos - ball.pos;
        if (away.norm() < kEps) away = Vec2(1.0, 0.0);
        targets[kMaxPlayers].add(ball.pos);
        targets[p.id.index()].add(ball.pos + away.normalized() * (ball_size + size + kEps));
        collided[kMaxPlayers] = true;
      }
    }
    for (int i = 0; i < kMaxPlayers; ++i) {
      PlayerState& a = state_.players[i];
      if (!a.enabled) continue;
      for (int j = i + 1; j < kMaxPlayers; ++j) {
        PlayerState& b = state_.players[j];
        if (!b.enabled) continue;
        const double sa = types_[a.type].player_size, sb = types_[b.type].player_size;
        if ((a.pos - b.pos).squaredNorm() >= std::pow(sa + sb, 2)) continue;
        any = true;
        a.flags.player_collision = b.flags.player_collision = true;
        collided[i] = collided[j] = true;
        const Vec2 mid = (a.pos + b.pos) / 2.0;
        Vec2 da = a.pos - mid, db = b.pos - mid;
        if (da.norm() < kEps && db.norm() < kEps) {
          const double ang = uniform(-std::numbers::pi, std::numbers::pi);
          da = Vec2(std::cos(ang), std::sin(ang));
          db = -da;
        }
        const double half = (sa + sb) / 2.0 + kEps;
        targets[i].add(mid + da.normalized() * half);
        targets[j].add(mid + db.normalized() * half);
      }
    }
    if (targets[kMaxPlayers].count > 0) ball.pos = targets[kMaxPlayers].sum / targets[kMaxPlayers].count;
    for (int i = 0; i < kMaxPlayers; ++i)
      if (targets[i].count > 0) state_.players[i].pos = targets[i].sum / targets[i].count;
    if (!any) break;
  }
  // Everything that collided bounces back with a tenth of its speed, once.
  if (collided[kMaxPlayers]) state_.ball.vel *= -0.1;
  for (int i = 0; i < kMaxPlayers; ++i)
    if (collided[i]) state_.players[i].vel *= -0.1;
}

void Simulation::updatePlayerCapacities() {
  for (PlayerState& p : state_.players) {
    if (!p.enabled) continue;
    updateStamina(p, types_[p.type], sp_);
    for (int& h : p.hear_capacity) h = std::min(h + sp_.hear_inc, sp_.hear_max);
    if (p.catch_ban > 0) --p.catch_ban;
  }
}

void Simulation::freshenFlags() {
  if (!flags_stale_) return;
  flags_stale_ = false;
  for (PlayerState& p : state_.players) {
    CycleFlags fresh;
    // Like the real server's state mask: a running tackle or foul freeze stays visible.
    if (p.tackle_cycles > 0) {
      fresh.tackle = p.flags.tackle;
      fresh.tackle_fault = p.flags.tackle_fault;
    }
    fresh.foul_charged = p.foul_charged_cycles > 0 && p.flags.foul_charged;
    p.flags = fresh;
  }
}

void Simulation::step() {
  freshenFlags();
  stepPlayers();
  GameState& g = state_.game;
  const PlayMode pm = g.play_mode;
  if (pm == PlayMode::BeforeKickOff) {
    // Nothing moves: angles commit, velocities and accelerations are dropped.
    for (PlayerState& p : state_.players) {
      if (!p.connected) continue;
      p.body_committed = p.body;
      p.neck_committed = p.neck;
      p.vel.setZero();
      p.accel.setZero();
    }
    state_.ball.vel.setZero();
    state_.ball.accel.setZero();
    ++g.stoppage;
    referees_->analyse();
  } else if (isStoppageMode(pm)) {
    clearBallCatcher();
    moveObjects();
    ++g.stoppage;
    referees_->analyse();
    if (g.play_mode != pm) {
      ++g.time;
      g.stoppage = 0;
    }
  } else if (pm != PlayMode::TimeOver) {
    moveObjects();
    ++g.time;
    g.stoppage = 0;
    referees_->analyse();
  } else {
    ++g.stoppage;
  }
  updatePlayerCapacities();
  for (PlayerState& p : state_.players) p.shown_flags = p.flags;
  flags_stale_ = true;  // cleared by the next command or step, so sensors and logs can read them now
}

}  // namespace pg::server
