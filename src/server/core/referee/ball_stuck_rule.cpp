#include "server/core/referee/ball_stuck_rule.h"

#include "server/core/referee/field_areas.h"
#include "server/core/simulation.h"

namespace pg::server {

void BallStuckRule::analyse() {
  const ServerParam& sp = sim_.serverParam();
  if (sp.ball_stuck_area <= 0.0 || sp.drop_ball_time <= 0) return;
  const Vec2 ball = sim_.state().ball.pos;
  if (sim_.state().game.play_mode != PlayMode::PlayOn || (ball - last_ball_pos_).norm() > sp.ball_stuck_area) {
    last_ball_pos_ = ball;
    counter_ = 0;
    return;
  }
  if (++counter_ >= sp.drop_ball_time) {
    last_ball_pos_ = ball;
    counter_ = 0;
    awardDropBall(sim_, ball);
  }
}

}  // namespace pg::server
