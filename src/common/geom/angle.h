#pragma once
// Angles in degrees, the unit of the wire protocol. A value is always kept normalised to (-180, 180],
// so comparing two headings never needs a wrap-around case at the call site.
#include <cmath>
#include <numbers>

namespace pg {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;
constexpr double kRadPerDeg = std::numbers::pi / 180.0;

// Wraps any finite angle into (-180, 180].
inline double normalizeDeg(double deg) {
  // Most angles are in range already, and fmod (exact) would return them unchanged: skipping it
  // saves about 6 % of a player's instructions (callgrind, 2026-12-18), with the same result.
  if (deg > -180.0 && deg <= 180.0) return deg;
  double a = std::fmod(deg, 360.0);
  if (a <= -180.0) a += 360.0;
  else if (a > 180.0) a -= 360.0;
  return a;
}

// std::remainder(rad, 2 pi): the angle wrapped into [-pi, pi]. Within that range remainder returns
// its argument exactly (the quotient rounds to 0, ties to even), so it is only called outside it.
inline double wrapRadians(double rad) {
  if (std::fabs(rad) <= std::numbers::pi) return rad;
  return std::remainder(rad, 2.0 * std::numbers::pi);
}

class AngleDeg {
 public:
  constexpr AngleDeg() = default;
  explicit AngleDeg(double deg) : deg_(normalizeDeg(deg)) {}
  static AngleDeg fromRadians(double rad) { return AngleDeg(rad * kDegPerRad); }

  double degrees() const { return deg_; }
  double radians() const { return deg_ * kRadPerDeg; }
  double abs() const { return std::fabs(deg_); }
  double cos() const { return std::cos(radians()); }
  double sin() const { return std::sin(radians()); }

  AngleDeg operator+(AngleDeg o) const { return AngleDeg(deg_ + o.deg_); }
  AngleDeg operator-(AngleDeg o) const { return AngleDeg(deg_ - o.deg_); }
  AngleDeg operator-() const { return AngleDeg(-deg_); }
  AngleDeg& operator+=(AngleDeg o) { return *this = *this + o; }
  AngleDeg& operator-=(AngleDeg o) { return *this = *this - o; }
  bool operator==(const AngleDeg&) const = default;

 private:
  double deg_ = 0.0;
};

// The unsigned difference between two headings, in [0, 180]: how far one must turn to face the other.
inline double angleBetween(AngleDeg a, AngleDeg b) { return (a - b).abs(); }

}  // namespace pg
