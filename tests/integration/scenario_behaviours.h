#pragma once
// The per-cycle behaviours the scenario player can run in the live tests. Each one decides from the
// world model only (own frame) and uses the project's skills; none of them looks at the truth.
#include <memory>
#include <string>

#include "common/geom/vector2.h"
#include "worldmodel/command.h"
#include "worldmodel/world_model.h"

namespace pg::live {

struct ScenarioSettings {
  std::string name;                 // stand | watch | run | intercept | pass | shoot | goalie
  Vec2 point_a = Vec2(-30.0, -10.0);// run: the two turning points; pass/shoot: point_a is the target
  Vec2 point_b = Vec2(-10.0, -10.0);
};

class Behaviour {
 public:
  virtual ~Behaviour() = default;
  // The commands of this cycle. Called once per cycle; only during play_on do the behaviours act.
  virtual CommandSet step(const WorldModel& wm) = 0;
};

// nullptr for an unknown name.
std::unique_ptr<Behaviour> makeBehaviour(const ScenarioSettings& settings);

}  // namespace pg::live
