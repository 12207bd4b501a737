#include "server/core/referee/field_areas.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "common/params/server_param.h"
#include "server/core/simulation.h"

namespace pg::server {
namespace {

constexpr double kEps = 1e-10;
constexpr double kHalfLength = ServerParam::kPitchLength * 0.5;
constexpr double kHalfWidth = ServerParam::kPitchWidth * 0.5;
constexpr double kPenaltyLength = ServerParam::kPenaltyAreaLength;
constexpr double kPenaltyHalfWidth = ServerParam::kPenaltyAreaWidth * 0.5;
constexpr double kGoalAreaLength = ServerParam::kGoalAreaLength;
constexpr double kGoalAreaHalfWidth = ServerParam::kGoalAreaWidth * 0.5;
constexpr double kClearDistance = ServerParam::kCenterCircleRadius;

bool covers(std::optional<Side> which, Side side) { return !which || *which == side; }

Vec2 nearestCircleEdge(const Vec2& center, double radius, const Vec2& p) {
  Vec2 d = p - center;
  if (d.norm() < kEps) d = Vec2(radius, 0.0);
  return center + d.normalized() * radius;
}

Vec2 rotateAbout(const Vec2& p, const Vec2& center, double angle_rad) {
  const Vec2 d = p - center;
  const double c = std::cos(angle_rad), s = std::sin(angle_rad);
  return center + Vec2(c * d.x() - s * d.y(), s * d.x() + c * d.y());
}

bool isIndirectMode(PlayMode pm) {
  switch (pm) {
    case PlayMode::BackPassLeft: case PlayMode::BackPassRight: case PlayMode::FoulChargeLeft:
    case PlayMode::FoulChargeRight: case PlayMode::FoulPushLeft: case PlayMode::FoulPushRight:
    case PlayMode::IndirectFreeKickLeft: case PlayMode::IndirectFreeKickRight:
      return true;
    default:
      return false;
  }
}

double clearDistanceFor(PlayMode pm, const Vec2& ball, double ball_size) {
  const bool short_clear =
      pm == PlayMode::IllegalDefenseLeft || pm == PlayMode::IllegalDefenseRight || pm == PlayMode::BackPassLeft ||
      pm == PlayMode::BackPassRight ||
      ((pm == PlayMode::FoulChargeLeft || pm == PlayMode::FoulPushLeft) && inPenaltyArea(Side::Left, ball, ball_size)) ||
      ((pm == PlayMode::FoulChargeRight || pm == PlayMode::FoulPushRight) && inPenaltyArea(Side::Right, ball, ball_size));
  return short_clear ? kGoalAreaLength : kClearDistance;
}

// Where a player inside the clearing circle goes, keeping it inside pitch+margin (the real
// referee's corner and touchline handling).
Vec2 clearedPosition(const Vec2& ball, const Vec2& pos, double radius, bool indirect, bool ball_at_corner) {
  constexpr double max_x = kHalfLength + ServerParam::kPitchMargin;
  constexpr double max_y = kHalfWidth + ServerParam::kPitchMargin;
  Vec2 p = nearestCircleEdge(ball, radius + 1e-5, pos);
  if (ball_at_corner && std::fabs(p.x()) > kHalfLength && std::fabs(p.y()) > kHalfWidth)
    p = rotateAbout(p, ball, std::numbers::pi);
  if (indirect && std::fabs(p.x()) > kHalfLength) {
    const double tangent = (p.y() - ball.y()) / (p.x() - ball.x());
    const double x = kHalfLength * (p.x() > 0.0 ? 1.0 : -1.0);
    p = Vec2(x, ball.y() + tangent * (x - ball.x()));
  }
  if (std::fabs(p.x()) > max_x) {
    const double theta = std::acos(std::clamp((max_x - std::fabs(ball.x())) / radius, -1.0, 1.0));
    const double dy = std::fabs(radius * std::sin(theta));
    p = Vec2(p.x() < 0.0 ? -max_x : max_x, ball.y() + (p.y() < ball.y() ? -dy - 1e-5 : dy + 1e-5));
  }
  if (std::fabs(p.y()) > max_y) {
    const double theta = std::acos(std::clamp((max_y - std::fabs(ball.y())) / radius, -1.0, 1.0));
    const double dx = std::fabs(radius * std::sin(theta));
    p = Vec2(ball.x() + (p.x() < ball.x() ? -dx - 1e-5 : dx + 1e-5), p.y() < 0.0 ? -max_y : max_y);
  }
  if (std::fabs(p.x()) > max_x || std::fabs(p.y()) > max_y) p = rotateAbout(p, ball, std::numbers::pi);
  return p;
}

}  // namespace

Vec2 truncateToPitch(Vec2 pos) {
  return {std::clamp(pos.x(), -kHalfLength, kHalfLength), std::clamp(pos.y(), -kHalfWidth, kHalfWidth)};
}

Vec2 moveOutOfPenalty(std::optional<Side> side, Vec2 pos) {
  auto push_out = [&](double sign) {
    if (sign * pos.x() >= kHalfLength - kPenaltyLength && std::fabs(pos.y()) <= kPenaltyHalfWidth) {
      pos.x() = sign * (kHalfLength - kPenaltyLength - kEps);
      pos.y() = pos.y() > 0 ? kPenaltyHalfWidth + kEps : -kPenaltyHalfWidth - kEps;
    }
  };
  if (covers(side, Side::Left)) push_out(-1.0);
  if (covers(side, Side::Right)) push_out(1.0);
  return pos;
}

Vec2 moveOutOfGoalArea(std::optional<Side> side, Vec2 pos) {
  auto push_out = [&](double sign) {
    if (sign * pos.x() >= kHalfLength - kGoalAreaLength && std::fabs(pos.y()) <= kGoalAreaHalfWidth)
      pos.x() = sign * (kHalfLength - kGoalAreaLength - kEps);
  };
  if (covers(side, Side::Left)) push_out(-1.0);
  if (covers(side, Side::Right)) push_out(1.0);
  return pos;
}

bool inPenaltyArea(std::optional<Side> side, const Vec2& pos, double ball_size) {
  auto inside = [&](double sign) {
    const double center_x = sign * (kHalfLength - kPenaltyLength * 0.5);
    return std::fabs(pos.x() - center_x) <= kPenaltyLength * 0.5 + ball_size &&
           std::fabs(pos.y()) <= kPenaltyHalfWidth + ball_size;
  };
  return (covers(side, Side::Left) && inside(-1.0)) || (covers(side, Side::Right) && inside(1.0));
}

void awardFreeKick(Simulation& sim, Side side, Vec2 pos) {
  pos = moveOutOfPenalty(opposite(side), truncateToPitch(pos));
  sim.placeBall(withSide(PlayMode::FreeKickLeft, side), side, pos);
}

void awardGoalKick(Simulation& sim, Side side, Vec2 pos) {
  pos.y() = pos.y() > 0 ? kGoalAreaHalfWidth : -kGoalAreaHalfWidth;
  pos.x() = (side == Side::Left ? -1.0 : 1.0) * (kHalfLength - kGoalAreaLength);
  sim.clearBallCatcher();
  sim.placeBall(withSide(PlayMode::GoalKickLeft, side), side, pos);
}

void awardKickIn(Simulation& sim, Side side, Vec2 pos) {
  sim.clearBallCatcher();
  sim.placeBall(withSide(PlayMode::KickInLeft, side), side, truncateToPitch(pos));
}

void awardCornerKick(Simulation& sim, Side side, Vec2 pos) {
  const double margin = sim.serverParam().ckick_margin;
  sim.clearBallCatcher();
  pos.y() = pos.y() > 0 ? kHalfWidth - margin : -kHalfWidth + margin;
  pos.x() = (side == Side::Left ? 1.0 : -1.0) * (kHalfLength - margin);
  sim.placeBall(withSide(PlayMode::CornerKickLeft, side), side, pos);
}

void awardDropBall(Simulation& sim, Vec2 pos) {
  sim.clearBallCatcher();
  pos = moveOutOfPenalty(std::nullopt, truncateToPitch(pos));
  sim.placeBall(PlayMode::DropBall, std::nullopt, pos);
  sim.placePlayersInField();
  sim.changePlayMode(PlayMode::PlayOn);
}

void clearPlayersFromBall(Simulation& sim, std::optional<Side> side) {
  WorldState& ws = sim.mutableState();
  const PlayMode pm = ws.game.play_mode;
  const Vec2 ball = ws.ball.pos;
  const double clear_dist = clearDistanceFor(pm, ball, sim.serverParam().ball_size);
  const bool indirect = isIndirectMode(pm);
  constexpr double max_x = kHalfLength + ServerParam::kPitchMargin;
  constexpr double max_y = kHalfWidth + ServerParam::kPitchMargin;
  const bool ball_at_corner = std::fabs(ball.x()) > max_x - clear_dist && std::fabs(ball.y()) > max_y - clear_dist;
  for (int loop = 0; loop < 10; ++loop) {
    bool moved = false;
    for (PlayerState& p : ws.players) {
      if (!p.enabled || !covers(side, p.id.side)) continue;
      if (indirect && std::fabs(p.pos.x()) >= kHalfLength) continue;  // defenders on the goal line may stay
      const double radius = clear_dist + sim.typeOf(p.id).player_size;
      if ((p.pos - ball).norm() < radius) {
        p.pos = clearedPosition(ball, p.pos, radius, indirect, ball_at_corner);
        p.vel.setZero();
        p.accel.setZero();
        moved = true;
      }
    }
    if (!moved) break;
    sim.collisions();
  }
}

void placePlayersInTheirField(Simulation& sim) {
  WorldState& ws = sim.mutableState();
  const PlayMode pm = ws.game.play_mode;
  const bool kick_off = sim.serverParam().forbid_kick_off_offside &&
                        (pm == PlayMode::KickOffLeft || pm == PlayMode::KickOffRight);
  for (PlayerState& p : ws.players) {
    if (!p.enabled) continue;
    const double size = sim.typeOf(p.id).player_size;
    const double sign = p.id.side == Side::Left ? 1.0 : -1.0;
    if (sign * p.pos.x() > 0) {
      if (kick_off) {
        p.pos = Vec2(-sign * size, p.pos.y());
      } else {
        // A random spot in the own half (half time).
        p.pos = Vec2(-sign * sim.uniform(0.0, kHalfLength), sim.uniform(-kHalfWidth, kHalfWidth));
      }
    }
    if (!sim.kickOffSide() || *sim.kickOffSide() != p.id.side) {
      const double radius = kClearDistance + size;
      if (p.pos.norm() < radius) {
        p.pos = nearestCircleEdge(Vec2(0.0, 0.0), radius, p.pos);  // velocity kept, as on the real server
      }
    }
  }
}

}  // namespace pg::server
