#include "server/core/simulation.h"

#include <algorithm>
#include <cmath>

#include "server/core/player_types.h"
#include "server/core/referee/referees.h"

namespace pg::server {
namespace {

// A player-type seed derived from the simulation seed when player::random_seed is -1, kept
// non-negative because it is announced as an int in player_param.
std::uint32_t derivedTypeSeed(std::uint64_t seed) {
  return static_cast<std::uint32_t>((seed ^ (seed >> 32)) & 0x7fffffffU);
}

}  // namespace

Simulation::Simulation(ServerParam sp, PlayerParam pp, std::uint64_t seed, bool noise)
    : sp_(std::move(sp)), pp_(std::move(pp)), noise_(noise), rng_(seed) {
  if (pp_.random_seed < 0) pp_.random_seed = static_cast<int>(derivedTypeSeed(seed));
  types_ = generatePlayerTypes(sp_, pp_, static_cast<std::uint32_t>(pp_.random_seed));
  for (int i = 0; i < kMaxPlayers; ++i) {
    PlayerState& p = state_.players[i];
    p.id = PlayerId::fromIndex(i);
    p.arm.timer = sp_.point_to_duration;
    recoverPlayer(p);
    placeAtBench(p);
  }
  kick_off_side_ = Side::Left;
  referees_ = makeReferees(*this);
}

Simulation::~Simulation() = default;

void Simulation::recoverPlayer(PlayerState& p) const {
  p.stamina = sp_.stamina_max;
  p.recovery = 1.0;
  p.effort = types_[p.type].effort_max;
  p.capacity = sp_.stamina_capacity;
  p.hear_capacity = {sp_.hear_max, sp_.hear_max};
}

void Simulation::placeAtBench(PlayerState& p) const {
  const double sign = p.id.side == Side::Left ? -1.0 : 1.0;
  p.pos = Vec2(sign * 3.0 * p.id.unum, -ServerParam::kPitchWidth * 0.5 - 3.0);
  p.vel.setZero();
  p.accel.setZero();
}

double Simulation::uniform(double lo, double hi) {
  if (lo > hi) std::swap(lo, hi);
  if (!noise_) return std::clamp(0.0, lo, hi);
  if (hi - lo < 1e-10) return (lo + hi) * 0.5;
  std::uniform_real_distribution<double> dist(lo, hi);
  return dist(rng_);
}

bool Simulation::bernoulli(double p) {
  p = std::clamp(p, 0.0, 1.0);
  if (!noise_) return p >= 0.5;
  std::bernoulli_distribution dist(p);
  return dist(rng_);
}

void Simulation::announce(std::string text) {
  events_.referee.push_back(std::move(text));
  events_.referee_times.push_back(state_.game.time);
}

SimEvents Simulation::takeEvents() {
  SimEvents out = std::move(events_);
  events_ = SimEvents{};
  return out;
}

void Simulation::changePlayMode(PlayMode mode) {
  state_.game.play_mode = mode;
  referees_->playModeChange(mode);
  if (isSetPlayFor(mode, Side::Left) || mode == PlayMode::IllegalDefenseRight) kick_off_side_ = Side::Left;
  else if (isSetPlayFor(mode, Side::Right) || mode == PlayMode::IllegalDefenseLeft) kick_off_side_ = Side::Right;
  else if (mode == PlayMode::DropBall) kick_off_side_.reset();
  if (mode == PlayMode::PlayOn) last_playon_start_ = state_.game.time;
  if (mode != PlayMode::GoalLeft && mode != PlayMode::GoalRight) announce(std::string(toString(mode)));
}

void Simulation::placeBall(std::optional<Side> kick_off_side, const Vec2& pos) {
  state_.ball.pos = pos;
  state_.ball.vel.setZero();
  state_.ball.accel.setZero();
  kick_off_side_ = kick_off_side;
}

void Simulation::placeBall(PlayMode mode, std::optional<Side> kick_off_side, const Vec2& pos) {
  placeBall(kick_off_side, pos);
  changePlayMode(mode);
}

bool Simulation::isDeadBallMode() const {
  switch (state_.game.play_mode) {
    case PlayMode::BeforeKickOff: case PlayMode::GoalLeft: case PlayMode::GoalRight: case PlayMode::OffsideLeft:
    case PlayMode::OffsideRight: case PlayMode::IllegalDefenseLeft: case PlayMode::IllegalDefenseRight:
    case PlayMode::FoulChargeLeft: case PlayMode::FoulChargeRight: case PlayMode::FoulPushLeft:
    case PlayMode::FoulPushRight: case PlayMode::BackPassLeft: case PlayMode::BackPassRight:
    case PlayMode::FreeKickFaultLeft: case PlayMode::FreeKickFaultRight: case PlayMode::CatchFaultLeft:
    case PlayMode::CatchFaultRight: case PlayMode::TimeOver:
      return true;
    default:
      return false;
  }
}

bool Simulation::teamEnabled(Side side) const {
  for (const PlayerState& p : state_.players)
    if (p.id.side == side && p.enabled) return true;
  return false;
}

bool Simulation::ballKickable(const PlayerState& p) const {
  return (state_.ball.pos - p.pos).norm() <= types_[p.type].kickableArea(sp_);
}

void Simulation::recoverAll() {
  for (PlayerState& p : state_.players)
    if (p.enabled) recoverPlayer(p);
}

void Simulation::score(Side side) {
  if (teamEnabled(side)) ++state_.game.score[sideIndex(side)];
}

void Simulation::callHalfTime(Side kick_off_side, int half_count) {
  clearBallCatcher();
  placeBall(kick_off_side, Vec2(0.0, 0.0));
  changePlayMode(PlayMode::BeforeKickOff);
  if (half_count < sp_.nr_normal_halfs)
    state_.game.time = sp_.halfTimeCycles() * half_count;
  else
    state_.game.time = sp_.normalTimeCycles() + sp_.extraHalfTimeCycles() * (half_count - sp_.nr_normal_halfs);
  state_.game.half = half_count + 1;
  // Only the capacity comes back at the start of extra time (spec 4.5).
  if (half_count == sp_.nr_normal_halfs)
    for (PlayerState& p : state_.players)
      if (p.enabled) p.capacity = sp_.stamina_capacity;
}

void Simulation::dropBall(const Vec2& pos) {
  clearBallCatcher();
  const Vec2 p(std::clamp(pos.x(), -ServerParam::kPitchLength / 2, ServerParam::kPitchLength / 2),
               std::clamp(pos.y(), -ServerParam::kPitchWidth / 2, ServerParam::kPitchWidth / 2));
  placeBall(PlayMode::DropBall, std::nullopt, p);
  placePlayersInField();
  changePlayMode(PlayMode::PlayOn);
}

void Simulation::placePlayersInField() {
  const double max_x = ServerParam::kPitchLength * 0.5 + ServerParam::kPitchMargin;
  const double max_y = ServerParam::kPitchWidth * 0.5 + ServerParam::kPitchMargin;
  for (PlayerState& p : state_.players) {
    if (!p.enabled || (std::fabs(p.pos.x()) <= max_x && std::fabs(p.pos.y()) <= max_y)) continue;
    // The nearest edge of the pitch+margin rectangle (velocity kept, as the real server does).
    const double dx = std::min(std::fabs(p.pos.x() - max_x), std::fabs(p.pos.x() + max_x));
    const double dy = std::min(std::fabs(p.pos.y() - max_y), std::fabs(p.pos.y() + max_y));
    if (dx < dy) p.pos.x() = std::clamp(p.pos.x(), -max_x, max_x), p.pos.y() = std::clamp(p.pos.y(), -max_y, max_y);
    else p.pos.y() = std::clamp(p.pos.y(), -max_y, max_y), p.pos.x() = std::clamp(p.pos.x(), -max_x, max_x);
  }
}

void Simulation::changePlayerType(PlayerId id, int type) {
  if (type < 0 || type >= static_cast<int>(types_.size())) return;
  PlayerState& p = state_.player(id);
  p.type = type;
  recoverPlayer(p);  // a substituted player comes on fresh
  events_.type_changes.push_back({id, type});
}

// At the first kick-off each team's goalie, then the others by uniform number, get the lowest type
// not yet used pt_max times (spec 4.6).
void Simulation::assignPlayerTypes() {
  for (Side side : {Side::Left, Side::Right}) {
    std::vector<int>& used = type_used_count_[sideIndex(side)];
    used.assign(types_.size(), 0);
    for (const PlayerState& p : state_.players)
      if (p.id.side == side && p.connected && p.type != 0) ++used[p.type];
  }
  if (pp_.allow_mult_default_type || (sp_.nr_normal_halfs == 0 && sp_.nr_extra_halfs == 0)) return;
  for (Side side : {Side::Left, Side::Right}) {
    if (!teamEnabled(side)) continue;
    std::vector<int>& used = type_used_count_[sideIndex(side)];  // types chosen by a coach keep their slot
    std::vector<PlayerState*> order;
    for (PlayerState& p : state_.players) {
      if (p.id.side != side || !p.connected) continue;
      if (p.goalie) order.insert(order.begin(), &p);
      else order.push_back(&p);
    }
    for (PlayerState* p : order) {
      if (p->type != 0 && used[p->type] <= pp_.pt_max) continue;
      for (int t = 0; t < static_cast<int>(types_.size()); ++t) {
        if (used[t] >= pp_.pt_max) continue;
        ++used[t];
        if (p->type != t) changePlayerType(p->id, t);
        break;
      }
    }
  }
}

void Simulation::kickOff() {
  const int half = sp_.halfTimeCycles();
  const int normal = sp_.normalTimeCycles();
  const int time = state_.game.time;
  const int extra = sp_.extraHalfTimeCycles();
  const bool at_half_start = half <= 0 || (time <= normal && time % half == 0) ||
                             (time > normal && extra > 0 && (time - normal) % extra == 0);
  if (!at_half_start) return;
  int current = time, length = half;
  if (time > normal) {
    current -= normal;
    length = extra;
  }
  const Side side = (length <= 0 || (current / length) % 2 == 0) ? Side::Left : Side::Right;
  if (sp_.nr_normal_halfs >= 0 && time < normal) recoverAll();
  placeBall(side, Vec2(0.0, 0.0));
  if (time == 0 && side == Side::Left) assignPlayerTypes();
  changePlayMode(withSide(PlayMode::KickOffLeft, side));
}

void Simulation::startKickOff() {
  if (sp_.keepaway) {
    changePlayMode(PlayMode::PlayOn);
    return;
  }
  kickOff();
}

}  // namespace pg::server
