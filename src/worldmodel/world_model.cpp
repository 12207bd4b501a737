// WorldModel: message dispatch, identity, parameters, time, play mode and score, and the queries.
// The per-cycle motion update is in world_update.cpp, the see handling in world_see.cpp.
#include "worldmodel/world_model.h"

#include <algorithm>
#include <type_traits>

#include "worldmodel/ball_model.h"

namespace pg {

bool BallRace::ourBall() const {
  int ours = self_cycles;
  if (teammate_cycles >= 0 && (ours < 0 || teammate_cycles < ours)) ours = teammate_cycles;
  if (ours < 0) return false;
  return opponent_cycles < 0 || ours <= opponent_cycles;
}

WorldModel::WorldModel(std::string team_name) : team_name_(std::move(team_name)) {
  types_.assign(18, PlayerType::fromServerParam(sp_));
  for (std::size_t i = 0; i < types_.size(); ++i) types_[i].id = static_cast<int>(i);
  self_.type = types_[0];
}

void WorldModel::apply(const SensorMessage& message) {
  std::visit(
      [this](const auto& m) {
        using T = std::decay_t<decltype(m)>;
        if constexpr (std::is_same_v<T, VisualObservation>) applySee(m);
        else if constexpr (std::is_same_v<T, BodySense>) applyBodySense(m);
        else if constexpr (std::is_same_v<T, HearMessage>) applyHear(m);
        else if constexpr (std::is_same_v<T, InitReply>) applyInit(m);
        else if constexpr (std::is_same_v<T, ServerParamMessage>) applyServerParam(m.params);
        else if constexpr (std::is_same_v<T, PlayerParamMessage>) applyPlayerParam(m.params);
        else if constexpr (std::is_same_v<T, PlayerTypeMessage>) applyPlayerType(m.type);
        else if constexpr (std::is_same_v<T, ChangePlayerType>) applyChangePlayerType(m);
      },
      message);
}

void WorldModel::applyInit(const InitReply& init) {
  self_.side = init.side;
  if (!init.reconnect) self_.unum = init.unum;
  // The server's starting spot, (-3 unum, -37) for the left team and the mirror for the right, is the
  // same in our own frame; the first see replaces it.
  self_.pos = Vec2(-3.0 * self_.unum, init.side == Side::Left ? -37.0 : 37.0);
  self_.vel = Vec2::Zero();
  self_.pos_error = 5.0;
  setPlayMode(init.play_mode);
}

void WorldModel::applyServerParam(const ServerParam& sp) {
  sp_ = sp;
  const PlayerType type0 = PlayerType::fromServerParam(sp_);
  types_[0] = type0;
  if (self_.type.id == 0) self_.type = type0;
}

void WorldModel::applyPlayerParam(const PlayerParam& pp) {
  pp_ = pp;
  if (pp.player_types > static_cast<int>(types_.size())) {
    const std::size_t old = types_.size();
    types_.resize(static_cast<std::size_t>(pp.player_types), types_[0]);
    for (std::size_t i = old; i < types_.size(); ++i) types_[i].id = static_cast<int>(i);
  }
}

void WorldModel::applyPlayerType(const PlayerType& type) {
  if (type.id < 0 || type.id > 1000) return;
  if (type.id >= static_cast<int>(types_.size())) types_.resize(static_cast<std::size_t>(type.id) + 1, types_[0]);
  types_[static_cast<std::size_t>(type.id)] = type;
  if (self_.type.id == type.id) self_.type = type;
}

void WorldModel::applyChangePlayerType(const ChangePlayerType& change) {
  if (!change.type) return;  // an opponent changed: the type is not told
  const PlayerType& type = playerType(*change.type);
  if (change.unum == self_.unum) {
    self_.type = type;
    return;
  }
  for (Player& p : players_)
    if (p.team == TeamRelation::Ours && p.unum == change.unum) p.type_id = type.id;
}

void WorldModel::setGoalie(bool goalie) { self_.goalie = goalie; }

const PlayerType& WorldModel::playerType(int id) const {
  if (id < 0 || id >= static_cast<int>(types_.size())) return types_[0];
  return types_[static_cast<std::size_t>(id)];
}

void WorldModel::applyHear(const HearMessage& hear) {
  switch (hear.sender) {
    case HearSender::Referee:
      // Referee messages come before the cycle's sense_body: their own time dates the restart.
      if (hear.referee.play_mode && *hear.referee.play_mode != PlayMode::PlayOn && *hear.referee.play_mode != play_mode_)
        restart_cycle_ = std::max(restart_cycle_, hear.time);
      applyReferee(hear.referee);
      break;
    case HearSender::Teammate:
      if (!hear.partial) last_teammate_message_ = hear;
      // A say is heard in the cycle after it was sent, and it was sent the cycle after the kick.
      if (!hear.partial && hear.text == kKickSay && hear.time - kKickSayDelay >= restart_cycle_ &&
          hear.time - kKickSayDelay >= last_touch_.cycle)
        last_touch_ = {TeamRelation::Ours, false, hear.unum, hear.time - kKickSayDelay, true};
      break;
    case HearSender::Opponent:
      if (!hear.partial && hear.text == kKickSay && hear.time - kKickSayDelay >= restart_cycle_ &&
          hear.time - kKickSayDelay >= last_touch_.cycle)
        last_touch_ = {TeamRelation::Theirs, false, 0, hear.time - kKickSayDelay, true};
      break;
    default: break;
  }
}

void WorldModel::applyReferee(const RefereeEvent& event) {
  if (event.goal_side) {
    (*event.goal_side == self_.side ? our_score_ : their_score_) = event.goal_count;
  }
  if (event.play_mode) setPlayMode(*event.play_mode);
}

void WorldModel::setPlayMode(PlayMode mode) {
  // A restart: nobody has touched the ball since (play_on keeps the set play taker's kick).
  // A kick heard of later but made before the restart does not count.
  if (mode != play_mode_ && mode != PlayMode::PlayOn) {
    last_touch_ = {};
    restart_cycle_ = std::max(restart_cycle_, time_.cycle);
  }
  play_mode_ = mode;
  // The referee puts the ball on the centre spot for every kick-off: known without seeing it.
  if (mode == PlayMode::BeforeKickOff || mode == PlayMode::KickOffLeft || mode == PlayMode::KickOffRight) {
    ball_.pos = Vec2::Zero();
    ball_.vel = Vec2::Zero();
    ball_.rel_pos = ball_.pos - self_.pos;
    ball_.pos_error = 0.0;
    ball_.last_seen_cycle = time_.cycle;
  }
}

bool WorldModel::canMove() const {
  return play_mode_ == PlayMode::BeforeKickOff || play_mode_ == PlayMode::GoalLeft ||
         play_mode_ == PlayMode::GoalRight;
}

bool WorldModel::objectsMove() const {
  return play_mode_ != PlayMode::BeforeKickOff && play_mode_ != PlayMode::TimeOver;
}

void WorldModel::updateTime(int server_time) {
  if (time_seen_ && server_time == time_.cycle) {
    ++time_.stoppage;
  } else {
    time_.cycle = server_time;
    time_.stoppage = 0;
  }
  time_seen_ = true;
}

// ---- queries ----

std::vector<const Player*> WorldModel::teammates() const {
  std::vector<const Player*> out;
  out.reserve(players_.size());
  for (const Player& p : players_)
    if (p.team == TeamRelation::Ours) out.push_back(&p);
  return out;
}

std::vector<const Player*> WorldModel::opponents() const {
  std::vector<const Player*> out;
  out.reserve(players_.size());
  for (const Player& p : players_)
    if (p.team == TeamRelation::Theirs) out.push_back(&p);
  return out;
}

const Player* WorldModel::teammate(int unum) const {
  for (const Player& p : players_)
    if (p.team == TeamRelation::Ours && p.unum == unum) return &p;
  return nullptr;
}

const Player* WorldModel::opponent(int unum) const {
  for (const Player& p : players_)
    if (p.team == TeamRelation::Theirs && p.unum == unum) return &p;
  return nullptr;
}

bool WorldModel::ballKickable() const {
  return ball_.everSeen() && ball_.rel_pos.norm() <= self_.kickableArea(sp_);
}

bool WorldModel::inOurPenaltyArea(const Vec2& p) const {
  const double front = -ServerParam::kPitchLength / 2 + ServerParam::kPenaltyAreaLength;
  return p.x() <= front + sp_.ball_size && p.x() >= -ServerParam::kPitchLength / 2 - sp_.ball_size &&
         std::abs(p.y()) <= ServerParam::kPenaltyAreaWidth / 2 + sp_.ball_size;
}

bool WorldModel::ballCatchable() const {
  if (!self_.goalie || play_mode_ != PlayMode::PlayOn || self_.catch_ban > 0) return false;
  if (!inOurPenaltyArea(ball_.pos) || ballConfidence() < 0.9) return false;
  const double reach = std::hypot(self_.type.catchableAreaLengthMax(sp_), sp_.catchable_area_w * 0.5);
  if (ball_.rel_pos.norm() > reach) return false;
  // The catch direction is limited to body +- 90 degrees.
  const double angle = (directionOf(ball_.rel_pos) - self_.body).abs();
  return angle <= sp_.max_catch_angle + 1e-9 || ball_.rel_pos.norm() < sp_.catchable_area_w * 0.5;
}

Vec2 WorldModel::ballPositionIn(int n) const { return ballPositionAfter(ball_.pos, ball_.vel, n, sp_.ball_decay); }
Vec2 WorldModel::ballVelocityIn(int n) const { return ballVelocityAfter(ball_.vel, n, sp_.ball_decay); }

InterceptInput WorldModel::interceptInputFor(const Player& p) const {
  InterceptInput in;
  in.pos = p.pos;
  in.vel = p.vel;
  in.body = p.body;
  const PlayerType& type = playerType(p.type_id < 0 ? 0 : p.type_id);
  in.control_radius = type.kickableArea(sp_);
  return in;
}

InterceptResult WorldModel::selfIntercept() const {
  InterceptInput in;
  in.pos = self_.pos;
  in.vel = self_.vel;
  in.body = self_.body;
  in.control_radius = self_.kickableArea(sp_);
  return estimateIntercept(in, self_.type, sp_, ball_.pos, ball_.vel, kInterceptHorizon, &intercept_cache_);
}

InterceptResult WorldModel::playerIntercept(const Player& p, int max_cycles) const {
  return estimateIntercept(interceptInputFor(p), playerType(p.type_id < 0 ? 0 : p.type_id), sp_, ball_.pos, ball_.vel,
                           max_cycles, &intercept_cache_);
}

BallRace WorldModel::ballRace() const {
  BallRace race;
  race.self_cycles = selfIntercept().cycles;
  for (const Player& p : players_) {
    if (p.confidence(time_.cycle) <= 0.0 || p.team == TeamRelation::Unknown) continue;
    const int cycles = playerIntercept(p).cycles;
    if (cycles < 0) continue;
    if (p.team == TeamRelation::Ours) {
      if (race.teammate_cycles < 0 || cycles < race.teammate_cycles) {
        race.teammate_cycles = cycles;
        race.fastest_teammate = &p;
      }
    } else if (race.opponent_cycles < 0 || cycles < race.opponent_cycles) {
      race.opponent_cycles = cycles;
      race.fastest_opponent = &p;
    }
  }
  return race;
}

const Player* WorldModel::nearestToBall(TeamRelation team) const {
  const Player* best = nullptr;
  double best_dist = 1e9;
  for (const Player& p : players_) {
    if (p.confidence(time_.cycle) <= 0.0) continue;
    if (team != TeamRelation::Unknown && p.team != team) continue;
    const double d = (p.pos - ball_.pos).norm();
    if (d < best_dist) {
      best_dist = d;
      best = &p;
    }
  }
  return best;
}

}  // namespace pg
