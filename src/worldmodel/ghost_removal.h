#pragma once

namespace pg {

// What happens to a remembered player that should be in the view cone but is missing from a see.
//   Fade: (our own rule) any player within 40 m and well inside the cone drops to half confidence, so
//         that it soon stops counting but is still there if it was only hidden.
//   ConeEdge: (UvA Trilearn Base 2003, WorldModel::removeGhosts in WorldModelUpdate.cpp) only opponents
//         (their goalie excepted) inside 0.65 of the half view angle: one near the cone's edge (within
//         20 degrees of it) is moved onto the edge at the same distance, if it could have run that far
//         since it was last seen; one deeper inside is forgotten (confidence 0). Teammates are left alone.
enum class GhostRemoval { Fade, ConeEdge };

}  // namespace pg
