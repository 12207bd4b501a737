// The once-per-cycle motion update at sense_body: self by dead reckoning (the sensed speed tells the
// velocity after the step, so the step's displacement is that velocity / decay), the ball and the other
// players by their decay models, plus the effect of the commands we reported sending.
#include <algorithm>
#include <cmath>

#include "worldmodel/kick_model.h"
#include "worldmodel/world_model.h"

namespace pg {

void WorldModel::recordCommand(const CommandSet& sent) {
  last_sent_ = sent;
  last_sent_valid_ = true;
}

void WorldModel::applyBodySense(const BodySense& body) {
  updateTime(body.time);
  ++step_;
  const bool moves = objectsMove();
  const Vec2 vel_before = self_.vel;
  const CommandCounters before = self_.counters;

  // Counters tell which of the commands we sent were executed.
  self_.counters.kick = body.kick_count;
  self_.counters.dash = body.dash_count;
  self_.counters.turn = body.turn_count;
  self_.counters.say = body.say_count;
  self_.counters.turn_neck = body.turn_neck_count;
  self_.counters.catch_count = body.catch_count;
  self_.counters.move = body.move_count;
  self_.counters.change_view = body.change_view_count;
  self_.counters.tackle = body.tackle_count;
  self_.counters.pointto = body.pointto_count;
  const bool first = last_sense_time_ < 0;
  last_sense_time_ = body.time;

  const BodyCommand& cmd = last_sent_.body;
  const bool turned = last_sent_valid_ && cmd.kind == BodyCommand::Kind::Turn && body.turn_count > before.turn;
  const bool moved = last_sent_valid_ && cmd.kind == BodyCommand::Kind::Move && body.move_count > before.move;
  const bool kicked = last_sent_valid_ && cmd.kind == BodyCommand::Kind::Kick && body.kick_count > before.kick;
  const bool neck_turned = last_sent_valid_ && last_sent_.turn_neck && body.turn_neck_count > before.turn_neck;

  kicked_last_step_ = kicked && !first;
  if ((kicked || body.tackle_count > before.tackle) && !first)
    last_touch_ = {TeamRelation::Ours, true, self_.unum, body.time - 1, false};
  // Ball first: our kick acts on the relative position before the step.
  if (kicked && !first) {
    const Vec2 accel = kickAcceleration(ball_.rel_pos, self_.body, cmd.power, cmd.dir, self_.type, sp_);
    ball_.vel = ballVelocityWithAccel(ball_.vel, accel, sp_);
  }
  if (moves) {
    ball_.pos += ball_.vel;
    ball_.vel *= sp_.ball_decay;
    ball_.pos_error += 0.05 * ball_.vel.norm() + 0.02;
  } else {
    ball_.vel = Vec2::Zero();
  }

  // Self: angles (turn noise is +-10 %, turn_neck is exact), then velocity and position.
  if (turned && !first) {
    const double moment = std::clamp(cmd.power, sp_.minmoment, sp_.maxmoment);
    self_.body += AngleDeg(moment / (1.0 + self_.type.inertia_moment * vel_before.norm()));
    self_.body_error += std::fabs(moment) * sp_.player_rand;
  }
  if (neck_turned && !first) {
    const double moment = std::clamp(*last_sent_.turn_neck, sp_.minneckmoment, sp_.maxneckmoment);
    self_.neck = AngleDeg(std::clamp(self_.neck.degrees() + moment, sp_.minneckang, sp_.maxneckang));
  }
  // The sensed neck is truncated towards zero (a 30 degree neck can read 29); keep our exact value
  // unless it is off by a whole degree or more.
  if (std::fabs(self_.neck.degrees() - body.head_angle) >= 1.0) self_.neck = AngleDeg(body.head_angle);

  self_.vel = polar(body.speed, self_.head() + AngleDeg(body.speed_dir));
  if (moved && !first) {
    self_.pos = cmd.target;
    self_.pos_error = 0.1;
  } else if (moves) {
    self_.pos += self_.vel / self_.type.player_decay;
    self_.pos_error += 0.02 + 0.05 * self_.vel.norm();
  }
  if (!moves) self_.vel = Vec2::Zero();

  // Stamina and the rest of sense_body.
  self_.stamina = body.stamina;
  self_.effort = body.effort;
  self_.capacity = body.capacity;
  if (self_.stamina <= sp_.recover_dec_thr * sp_.stamina_max)
    self_.recovery = std::max(sp_.recover_min, self_.recovery - sp_.recover_dec);
  self_.view_width = body.view_width;
  self_.tackle_expires = body.tackle_expires;
  self_.foul_charged = body.foul_charged;
  self_.card = body.card;
  self_.collided_ball = body.collided_ball;
  self_.collided_player = body.collided_player;
  self_.collided_post = body.collided_post;
  if (body.catch_count > before.catch_count) self_.catch_ban = sp_.catch_ban_cycle;
  else if (self_.catch_ban > 0) --self_.catch_ban;
  if (body.collided_ball && moves) ball_.vel *= -0.1;

  advancePlayers();
  ball_.rel_pos = ball_.pos - self_.pos;
  last_sent_ = CommandSet{};
  last_sent_valid_ = false;
  last_body_ = body;
}

void WorldModel::advancePlayers() {
  if (!objectsMove()) {
    for (Player& p : players_) p.vel = Vec2::Zero();
    return;
  }
  for (Player& p : players_) {
    const double decay = playerType(p.type_id < 0 ? 0 : p.type_id).player_decay;
    p.pos += p.vel;
    p.vel *= decay;
    p.pos_error += 0.6;  // an unseen player may dash about 0.6 m per cycle
  }
}

}  // namespace pg
