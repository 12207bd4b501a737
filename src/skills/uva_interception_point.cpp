#include "skills/uva_interception_point.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "skills/uva_move_to_pos.h"
#include "worldmodel/ball_model.h"

namespace pg::skills {
namespace {

using Rule = UvaInterceptRule;

bool insideField(const Vec2& p) {
  return std::fabs(p.x()) < ServerParam::kPitchLength / 2 - Rule::kFieldMargin &&
         std::fabs(p.y()) < ServerParam::kPitchWidth / 2 - Rule::kFieldMargin;
}

// One cycle of the ball's path as UvA sees it: where the ball is, and the step that brought it there
// (its current velocity at cycle 0).
struct BallAt {
  Vec2 pos;
  Vec2 step;
};

// The ball's noise-free path, cycles 0..horizon.
std::vector<BallAt> ballPath(const Vec2& pos, const Vec2& vel, double decay, int horizon) {
  std::vector<BallAt> path;
  path.reserve(static_cast<std::size_t>(horizon) + 1);
  path.push_back({pos, vel});
  Vec2 p = pos, v = vel;
  for (int t = 1; t <= horizon; ++t) {
    p += v;
    path.push_back({p, v});
    v *= decay;
  }
  return path;
}

// The running state of the scan over the ball's cycles.
struct Scan {
  int first = -1;
  int safer = -1;
  double safer_distance = Rule::kSaferStartDistance;  // the run's end distance at the safer point
  int old = -1;
  double old_offset = Rule::kOldPointRadius;          // the ball's distance from the previous point there
};

// A reachable cycle t whose ball lies nearer the previous point than any before, with the ball still
// fast and the run ending close to it: the old point moves here.
bool takeAsOld(Scan& scan, int t, const BallAt& ball, double end_distance, double kick_dist,
               const std::optional<Vec2>& previous) {
  if (!previous) return false;
  const double offset = (ball.pos - *previous).norm();
  if (offset >= scan.old_offset || end_distance >= Rule::kOldEndRatio * kick_dist ||
      ball.step.norm() <= Rule::kOldBallSpeed)
    return false;
  scan.old = t;
  scan.old_offset = offset;
  // UvA resets the safer chain's bound to the old point's end distance.
  scan.safer_distance = end_distance;
  return true;
}

// A reachable cycle t that ends the run closer to the ball than the safer point so far, within 3
// cycles of it (or of the old point), while that one still ended beyond half the kickable distance.
void extendSaferChain(Scan& scan, int t, const BallAt& ball, double end_distance, double kick_dist) {
  const bool near_in_time = t <= scan.safer + Rule::kSaferStep || (scan.old >= 0 && t <= scan.old + Rule::kSaferStep);
  if (end_distance >= scan.safer_distance || scan.safer_distance <= Rule::kSaferEndRatio * kick_dist || !near_in_time ||
      std::fabs(ball.pos.y()) >= Rule::kSaferMaxAbsY || std::fabs(ball.pos.x()) >= Rule::kSaferMaxAbsX)
    return;
  scan.safer = t;
  scan.safer_distance = end_distance;
  // An old point just before a safer one moves along with it.
  if (scan.old == t - 1) scan.old = t;
}

}  // namespace

UvaInterceptChoice chooseUvaInterceptionPoint(const Self& self, const ServerParam& sp, const Vec2& ball_pos,
                                              const Vec2& ball_vel, const std::optional<Vec2>& previous) {
  const double kick_dist = self.kickableArea(sp);
  const std::vector<BallAt> path = ballPath(ball_pos, ball_vel, sp.ball_decay, Rule::kHorizon);
  Scan scan;
  for (int t = 0; t <= Rule::kHorizon; ++t) {
    if (scan.first >= 0 && t > scan.first + Rule::kPastFirst) break;
    const BallAt& ball = path[static_cast<std::size_t>(t)];
    // UvA stops at the first ball position outside the field.
    if (!insideField(ball.pos)) break;
    // Too far to get there even at top speed (UvA's rough test, distance over speed against cycles
    // plus the kickable distance): not simulated.
    const Vec2 drift = uvaDriftedPosition(self, std::min(t, Rule::kDriftCycles));
    if ((drift - ball.pos).norm() / self.type.player_speed_max > t + kick_dist) continue;
    const double end_distance = (uvaForecastRun(self, sp, ball.pos, t).pos - ball.pos).norm();
    if (end_distance >= kick_dist) continue;
    if (scan.first < 0) scan.first = scan.safer = t;
    if (!takeAsOld(scan, t, ball, end_distance, kick_dist, previous))
      extendSaferChain(scan, t, ball, end_distance, kick_dist);
  }
  UvaInterceptChoice choice;
  choice.first = scan.first;
  choice.old = scan.old;
  choice.safer = scan.safer;
  if (scan.old >= 0 && scan.safer <= scan.old + Rule::kOldKeptUntil)
    choice.cycles = scan.old;
  else if (scan.first >= 0)
    choice.cycles = scan.first;
  choice.point = ballPositionAfter(ball_pos, ball_vel, choice.cycles, sp.ball_decay);
  return choice;
}

std::optional<Vec2> rememberedPoint(const UvaInterceptMemory& memory, const GameTime& now) {
  if (!memory.point) return std::nullopt;
  // UvA's Time difference: cycles while the clock runs, stoppage steps while it stands.
  const int elapsed =
      now.cycle != memory.when.cycle ? now.cycle - memory.when.cycle : now.stoppage - memory.when.stoppage;
  if (elapsed > UvaInterceptRule::kMemoryCycles) return std::nullopt;
  return memory.point;
}

}  // namespace pg::skills
