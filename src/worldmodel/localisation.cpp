// Self localisation from one see.
//
// Method, and why:
//  1. Head angle first. A seen field line gives it almost exactly: the server reports the angle at which
//     the line of sight meets the line, which depends on the head angle only (±0.5° from rounding). The
//     line's reference normal points from the player towards the line, so it flips when we stand beyond
//     it; we take the in-pitch normal and flip it if the resulting position lies beyond the line.
//     Without a line, two flags far apart in direction give the position as the intersection of their
//     distance circles (the side chosen by where their bearings agree), and from it the head angle.
//  2. Then a weighted least-squares fit of (x, y, head) to every named flag by Gauss-Newton. Each flag
//     contributes its distance and its direction, weighted by the server's quantisation: the distance
//     is rounded in log space (step 0.01, i.e. ±0.5 % of d) and then to 0.1 m, the direction to 1°.
//     Fitting the head together with the position removes the systematic error a slightly wrong head
//     angle would otherwise cause at long range, and many flags average the rounding away.
//  The caller (WorldModel) falls back to dead reckoning from the dash/turn commands it sent when a
//  see has too few flags to localise.
#include "worldmodel/localisation.h"

#include <Eigen/Dense>
#include <cmath>
#include <array>
#include <span>

#include "common/field/landmarks.h"

namespace pg {
namespace {

struct FlagObservation {
  Vec2 pos;      // landmark in our frame
  double dist;
  double dir;    // degrees, relative to head
  double dist_sigma;  // distSigma(dist), computed once per see rather than per Gauss-Newton step
};

double distSigma(double d) {
  const double log_part = 0.01 / std::sqrt(12.0) * d;
  const double round_part = 0.1 / std::sqrt(12.0);
  return std::sqrt(log_part * log_part + round_part * round_part) + 1e-3;
}
const double kDirSigmaRad = (1.0 / std::sqrt(12.0)) * kRadPerDeg + 1e-4;

// Head angle from a line given the reference normal's direction (own frame).
AngleDeg headFromLine(double line_dir, AngleDeg normal) {
  const double a = line_dir < 0.0 ? line_dir + 90.0 : line_dir - 90.0;  // angle of normal relative to head
  return normal - AngleDeg(a);
}

// Head candidate for `line` with the normal pointing from the pitch centre outwards, and whether a
// player at `pos` would actually be beyond that line (then the normal must be flipped).
struct LineGeometry {
  Vec2 mid;
  AngleDeg outward;
};
LineGeometry lineGeometry(int index, const SideFrame& frame) {
  const FieldLine& line = fieldLines()[static_cast<std::size_t>(index)];
  const Vec2 mid = frame.toLocal(Vec2((line.from + line.to) * 0.5));
  return {mid, directionOf(mid)};
}
bool beyondLine(const Vec2& pos, const LineGeometry& g) {
  return (pos - g.mid).dot(unitVector(g.outward)) > 0.0;
}

Vec2 meanPosition(std::span<const FlagObservation> flags, AngleDeg head) {
  Vec2 sum = Vec2::Zero();
  double weight = 0.0;
  for (const auto& f : flags) {
    const double w = 1.0 / (f.dist_sigma * f.dist_sigma + std::pow(f.dist * kDirSigmaRad, 2));
    sum += w * (f.pos - polar(f.dist, head + AngleDeg(f.dir)));
    weight += w;
  }
  return sum / weight;
}

// Position from two flags' distance circles; the head angles implied by both flags must agree.
std::optional<PoseEstimate> fromFlagPair(const FlagObservation& a, const FlagObservation& b) {
  const Vec2 d = b.pos - a.pos;
  const double base = d.norm();
  if (base < 1e-6) return std::nullopt;
  const double along = (a.dist * a.dist - b.dist * b.dist + base * base) / (2.0 * base);
  const double h2 = a.dist * a.dist - along * along;
  const double h = h2 > 0.0 ? std::sqrt(h2) : 0.0;
  const Vec2 e = d / base;
  const Vec2 n(-e.y(), e.x());
  std::optional<PoseEstimate> best;
  double best_mismatch = 1e9;
  for (const double sign : {1.0, -1.0}) {
    const Vec2 p = a.pos + e * along + n * (sign * h);
    const AngleDeg head_a = directionOf(a.pos - p) - AngleDeg(a.dir);
    const AngleDeg head_b = directionOf(b.pos - p) - AngleDeg(b.dir);
    const double mismatch = angleBetween(head_a, head_b);
    if (mismatch < best_mismatch) {
      best_mismatch = mismatch;
      PoseEstimate e2;
      e2.pos = p;
      e2.head = head_a + AngleDeg((head_b - head_a).degrees() * 0.5);
      best = e2;
    }
  }
  return best;
}

// The normal equations of one Gauss-Newton step, J^T W J and J^T W r, summed term by term in the
// order of the matrix form they replace (per flag its distance term, then its direction term), so the
// sums are bit for bit the same: J^T W J is symmetric, so six of its nine sums are kept, and a distance
// term has no head part (its products with that zero add nothing; a non-finite residual ends the fit
// either way).
struct NormalEquations {
  double xx = 0.0, xy = 0.0, xh = 0.0, yy = 0.0, yh = 0.0, hh = 0.0;  // J^T W J
  double gx = 0.0, gy = 0.0, gh = 0.0;                                // J^T W r

  void addDistance(double jx, double jy, double residual, double variance) {
    xx += jx * jx / variance;
    xy += jx * jy / variance;
    yy += jy * jy / variance;
    gx += jx * residual / variance;
    gy += jy * residual / variance;
  }
  void add(double jx, double jy, double jh, double residual, double variance) {
    xx += jx * jx / variance;
    xy += jx * jy / variance;
    xh += jx * jh / variance;
    yy += jy * jy / variance;
    yh += jy * jh / variance;
    hh += jh * jh / variance;
    gx += jx * residual / variance;
    gy += jy * residual / variance;
    gh += jh * residual / variance;
  }
  Eigen::Matrix3d matrix() const {
    Eigen::Matrix3d m;
    m << xx, xy, xh, xy, yy, yh, xh, yh, hh;
    return m;
  }
};

// Gauss-Newton on (x, y, head) over all flags; `line_head` adds a prior on the head when a line was seen.
PoseEstimate refine(PoseEstimate start, std::span<const FlagObservation> flags, std::optional<AngleDeg> line_head) {
  Eigen::Vector3d x(start.pos.x(), start.pos.y(), start.head.radians());
  const double line_sigma = 0.5 / std::sqrt(3.0) * kRadPerDeg;
  const double dir_variance = kDirSigmaRad * kDirSigmaRad;
  Eigen::Matrix3d normal = Eigen::Matrix3d::Identity();
  for (int iteration = 0; iteration < 6; ++iteration) {
    NormalEquations sums;
    for (const auto& f : flags) {
      const double dx = f.pos.x() - x(0), dy = f.pos.y() - x(1);
      const double r2 = std::max(dx * dx + dy * dy, 1e-6), r = std::sqrt(r2);
      // distance residual; d(predicted dist)/d(x, y, h) = (-dx / r, -dy / r, 0)
      sums.addDistance(-dx / r, -dy / r, f.dist - r, f.dist_sigma * f.dist_sigma);
      // direction residual; d(predicted dir)/d(x, y, h) = (dy / r2, -dx / r2, -1)
      const double predicted = std::atan2(dy, dx) - x(2);
      const double ra = wrapRadians(f.dir * kRadPerDeg - predicted);
      sums.add(dy / r2, -dx / r2, -1.0, ra, dir_variance);
    }
    normal = sums.matrix();
    Eigen::Vector3d gradient(sums.gx, sums.gy, sums.gh);
    if (line_head) {
      const double rh = wrapRadians(line_head->radians() - x(2));
      normal(2, 2) += 1.0 / (line_sigma * line_sigma);
      gradient(2) += rh / (line_sigma * line_sigma);
    }
    const Eigen::Vector3d step = normal.ldlt().solve(gradient);
    if (!step.allFinite()) break;
    x += step;
    if (step.head<2>().norm() < 1e-4 && std::fabs(step(2)) < 1e-6) break;
  }
  const Eigen::Matrix3d covariance = normal.inverse();
  PoseEstimate out = start;
  if (!x.allFinite() || !covariance.allFinite()) return start;
  out.pos = Vec2(x(0), x(1));
  out.head = AngleDeg::fromRadians(x(2));
  out.pos_error = std::sqrt(std::max(covariance(0, 0) + covariance(1, 1), 0.0));
  out.head_error = std::sqrt(std::max(covariance(2, 2), 0.0)) * kDegPerRad;
  return out;
}

}  // namespace

Vec2 seenToVelocity(const Vec2& self_vel, AngleDeg head, double dist, double dir, double dist_chg, double dir_chg) {
  const AngleDeg bearing = head + AngleDeg(dir);
  const Vec2 e = unitVector(bearing);
  const Vec2 perpendicular(-e.y(), e.x());
  return self_vel + e * dist_chg + perpendicular * (dir_chg * kRadPerDeg * dist);
}

std::optional<PoseEstimate> estimatePose(const VisualObservation& see, const SideFrame& frame,
                                         std::optional<AngleDeg> head_hint) {
  // On the stack: a see names each landmark at most once (a longer list is cut, never overrun).
  std::array<FlagObservation, kLandmarkCount> flag_store;
  std::size_t flag_count = 0;
  for (const auto& seen : see.landmarks) {
    if (seen.index < 0 || seen.index >= kLandmarkCount || seen.dist <= 0.0) continue;
    if (flag_count == flag_store.size()) break;
    flag_store[flag_count++] = {frame.toLocal(landmarks()[static_cast<std::size_t>(seen.index)].position), seen.dist,
                                seen.dir, distSigma(seen.dist)};
  }
  const std::span<const FlagObservation> flags(flag_store.data(), flag_count);

  std::optional<AngleDeg> line_head;
  std::optional<Vec2> line_start;  // meanPosition(flags, *line_head), kept when the head stays
  if (!see.lines.empty() && see.lines.front().index >= 0 && see.lines.front().index < 4) {
    const SeenLine& line = see.lines.front();
    const LineGeometry g = lineGeometry(line.index, frame);
    line_head = headFromLine(line.dir, g.outward);
    // Two lines are only seen from outside the pitch; one line may also be seen from beyond it.
    if (!flags.empty() && see.lines.size() == 1) line_start = meanPosition(flags, *line_head);
    if (!flags.empty() && (see.lines.size() > 1 || beyondLine(*line_start, g))) {
      line_head = headFromLine(line.dir, g.outward + AngleDeg(180.0));
      line_start.reset();
    }
  }

  PoseEstimate start;
  if (line_head && !flags.empty()) {
    start.head = *line_head;
    start.pos = line_start ? *line_start : meanPosition(flags, *line_head);
  } else if (flags.size() >= 2) {
    // The pair with the widest angular separation among the flags gives the best-conditioned start.
    std::size_t bi = 0, bj = 1;
    double widest = -1.0;
    for (std::size_t i = 0; i < flags.size(); ++i)
      for (std::size_t j = i + 1; j < flags.size(); ++j) {
        const double sep = std::fabs(flags[i].dir - flags[j].dir);
        if (sep > widest) { widest = sep; bi = i; bj = j; }
      }
    auto pair = fromFlagPair(flags[bi], flags[bj]);
    if (!pair) return std::nullopt;
    start = *pair;
  } else if (flags.size() == 1 && (line_head || head_hint)) {
    start.head = line_head ? *line_head : *head_hint;
    start.pos = meanPosition(flags, start.head);
  } else {
    return std::nullopt;
  }
  start.flags_used = static_cast<int>(flags.size());
  start.pos_error = flags.size() == 1 ? distSigma(flags[0].dist) + flags[0].dist * 0.02 : 1.0;
  start.head_error = line_head ? 0.5 : 2.0;
  if (flags.size() >= 2) return refine(start, flags, line_head);
  return start;
}

}  // namespace pg
