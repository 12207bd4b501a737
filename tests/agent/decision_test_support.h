#pragma once
// Hand-built situations and a scripted pass selector for the decision tests.
#include <string>
#include <vector>

#include "agent/decision.h"
#include "formations/formation.h"

namespace pg::test {

inline FormationSet projectFormations() {
  auto r = loadFormations(std::string(PASSGRAD_SOURCE_DIR) + "/conf/formations.conf");
  return std::get<FormationSet>(std::move(r));
}

// Records every call and answers with a fixed decision.
class ScriptedPassSelector final : public PassSelector {
 public:
  explicit ScriptedPassSelector(PassDecision answer) : answer_(answer) {}
  PassDecision choose(const Situation& s, std::mt19937_64&) override {
    ++calls;
    last_teammates = s.teammates.size();
    return answer_;
  }
  int calls = 0;
  std::size_t last_teammates = 0;

 private:
  PassDecision answer_;
};

inline KnownPlayer mate(int unum, Vec2 pos, int intercept = -1, bool goalie = false) {
  KnownPlayer k;
  k.unum = unum;
  k.pos = pos;
  k.intercept_cycles = intercept;
  k.goalie = goalie;
  return k;
}

// Player `unum` in play on at `pos`, ball at `ball`.
inline Situation playOn(int unum, Vec2 pos, Vec2 ball) {
  Situation s;
  s.mode = PlayMode::PlayOn;
  s.our_side = Side::Left;
  s.self_unum = unum;
  s.self_goalie = unum == 1;
  s.self_pos = pos;
  s.ball_pos = ball;
  s.cycle = 500;
  s.cycles_in_mode = 10;
  return s;
}

}  // namespace pg::test
