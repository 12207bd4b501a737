#include "truth_possession.h"

namespace pg::reference {
namespace {

learning::SeenPlayer seen(const Vec2& global, Side our_side) {
  learning::SeenPlayer p;
  p.position = our_side == Side::Left ? global : Vec2(-global);  // the team's own frame
  return p;
}

int index(Side side) { return side == Side::Left ? 0 : 1; }

}  // namespace

learning::PossessionObservation observationFor(const TruthSnapshot& snapshot, Side our_side) {
  const std::vector<Vec2>& ours = our_side == Side::Left ? snapshot.left : snapshot.right;
  const std::vector<Vec2>& theirs = our_side == Side::Left ? snapshot.right : snapshot.left;
  learning::PossessionObservation obs;
  obs.cycle = snapshot.cycle;
  obs.play_mode = snapshot.mode;
  obs.our_side = our_side;
  if (ours.empty()) {
    obs.nearest = theirs.empty() ? learning::NearestToBall::Unknown : learning::NearestToBall::Them;
    return obs;
  }
  // The view of a player that sees everyone: itself (any teammate will do, nearestToBall takes the
  // nearest of self and teammates), its teammates and the opponents.
  learning::WorldView view;
  view.current_cycle = snapshot.cycle;
  view.self_position = seen(ours.front(), our_side).position;
  for (std::size_t i = 1; i < ours.size(); ++i) view.teammates.push_back(seen(ours[i], our_side));
  for (const Vec2& p : theirs) view.opponents.push_back(seen(p, our_side));
  obs.nearest = learning::nearestToBall(view, seen(snapshot.ball, our_side).position);
  return obs;
}

void TruthPossession::keep(Side side, const std::optional<learning::Episode>& e) {
  if (e && e->team == learning::Team::Us) episodes_.push_back({side, *e});
}

void TruthPossession::observe(const TruthSnapshot& snapshot) {
  for (Side side : {Side::Left, Side::Right}) {
    const learning::PossessionUpdate u = trackers_[index(side)].observe(observationFor(snapshot, side));
    keep(side, u.ended);
  }
}

void TruthPossession::finish(int cycle) {
  for (Side side : {Side::Left, Side::Right})
    keep(side, trackers_[index(side)].close(cycle, learning::EpisodeEnd::GameEnd));
}

}  // namespace pg::reference
