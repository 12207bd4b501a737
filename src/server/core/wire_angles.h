#pragma once
// How rcssserver prints an angle it holds in radians through an `int`: the degrees are truncated
// towards zero after the radian round trip, so 30 degrees prints as 29. Our state holds degrees; the
// trainer's look and see_global print body and neck this way.
#include "common/geom/angle.h"

namespace pg::server {

inline int truncatedWireDegrees(double deg) { return static_cast<int>(normalizeDeg(deg) * kRadPerDeg * kDegPerRad); }

}  // namespace pg::server
