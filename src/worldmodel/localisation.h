#pragma once
// Self localisation from one see message (see localisation.cpp for the method and why).
#include <optional>

#include "common/geom/side.h"
#include "common/geom/vector2.h"
#include "worldmodel/sensor_messages.h"

namespace pg {

struct PoseEstimate {
  Vec2 pos = Vec2::Zero();   // own frame
  AngleDeg head;             // own frame: body + neck
  double pos_error = 0.0;    // rough 1-sigma [m]
  double head_error = 0.0;   // rough 1-sigma [deg]
  int flags_used = 0;
};

// `frame` maps the global landmark table into our own frame. `head_hint` (e.g. predicted from the last
// pose and the turns sent) resolves the case of no line and a single flag; without it such a see gives
// nullopt. Returns nullopt when the see carries too little to localise.
std::optional<PoseEstimate> estimatePose(const VisualObservation& see, const SideFrame& frame,
                                         std::optional<AngleDeg> head_hint = std::nullopt);

// Position of a seen object (dist, dir relative to the head) given our pose.
inline Vec2 seenToPosition(const Vec2& self_pos, AngleDeg head, double dist, double dir) {
  return self_pos + polar(dist, head + AngleDeg(dir));
}
// Velocity of a seen object from distchg/dirchg, given our velocity: the relative velocity has a radial
// part distchg and a tangential part dirchg (deg) * dist * pi/180.
Vec2 seenToVelocity(const Vec2& self_vel, AngleDeg head, double dist, double dir, double dist_chg, double dir_chg);

}  // namespace pg
